// A seeded generator of vrpc-map files (maps/README.md) for testing the
// whole pipeline on maps it was not tuned on: a building of random size cut
// into rooms (recursive splitting, or a corridor with rooms off it), walls
// with doors of random widths, furniture that never closes a door, a region
// per room (and optionally a doorway region overlapping two rooms and a
// region spanning two rooms), prior object instances, declared classes
// without instances, a start pose and the robot's footprint. The output is
// the text of a map file, read by world::load_map like any user-written one.
// docs/GENERATED_WORLDS.md describes the family.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/world/geometry.h"

namespace vrpc::gen {

/// How the building is cut into rooms.
enum class Topology {
  kAny,       ///< one of the two below, drawn from the seed
  kSplit,     ///< recursive splitting of the building (rooms open into each other)
  kCorridor,  ///< a corridor across the building with rooms off one or both sides
};

/// One object class the generator puts prior instances of.
struct ClassSpec {
  std::string name;      ///< the class (a mission proposition); see backends::default_shape
  int min_count = 0;     ///< fewest prior instances
  int max_count = 2;     ///< most prior instances; 0 instances means the class is only declared
  double radius = 1;     ///< interaction radius of its instances, metres
  bool movable = false;  ///< the `movable:` flag of its instances
};

/// The default classes: nurse, doctor, patient (people, radius 1 m), can
/// (0.8 m), bottle and bag (0.6 m), each with 0–2 prior instances (can 1–3).
std::vector<ClassSpec> default_classes();

/// What generate_map varies, with its ranges. Lengths are metres.
struct MapOptions {
  double min_side = 10;                ///< smallest building side
  double max_side = 30;                ///< largest building side
  Topology topology = Topology::kAny;  ///< how the building is cut
  int min_rooms = 3;                   ///< fewest rooms (a corridor counts as a room)
  int max_rooms = 9;                   ///< most rooms (fewer when the building is too small)
  double min_room_side = 3.0;          ///< smallest side of a room
  double min_corridor_width = 1.8;     ///< corridor topology: corridor width range
  double max_corridor_width = 3.0;     ///< corridor topology: corridor width range
  double wall_thickness = 0.15;        ///< the map's `wall_thickness`
  double footprint_radius = 0.35;      ///< the robot's footprint radius
  /// Clear width of a comfortable door (between the wall faces), drawn in
  /// [min_door_width, max_door_width].
  double min_door_width = 1.05;
  double max_door_width = 1.6;           ///< see min_door_width
  double narrow_door_probability = 0.2;  ///< per door: narrow instead of comfortable
  /// Clear width of a narrow door, drawn in [narrow_door_width, min_door_width];
  /// must leave the footprint at least 0.1 m either side (the runtime's
  /// navigation grid inflates the footprint by 0.07 m).
  double narrow_door_width = 0.95;
  double extra_door_probability =
      0.3;  ///< per wall between rooms not yet joined: a second door (a loop)
  /// Furniture pieces per 10 m² of room floor (the count per room is drawn in
  /// [0, density × area / 10], at most max_furniture_per_room).
  double furniture_density = 1.0;
  int max_furniture_per_room = 5;                      ///< see furniture_density
  std::vector<ClassSpec> classes = default_classes();  ///< prior instances to place
  /// At least this many classes end up declared without a prior instance
  /// (classes with min_count 0 are set to 0 when too few drew 0).
  int min_declared_only = 1;
  double overlap_region_probability = 0.5;  ///< a doorway region overlapping two rooms
  double span_region_probability = 0.5;     ///< a region covering two rooms joined by a door
};

/// What generate_map drew, as data (metres, the map's coordinates).
struct MapSummary {
  /// A room of the building (its region has the room's name).
  struct Room {
    std::string name;       ///< its region's name: R1, R2, ...
    world::Box2 box;        ///< wall centre lines around it
    bool corridor = false;  ///< the corridor of the corridor topology
  };
  /// A gap in the wall between two rooms.
  struct Door {
    int room_a = 0, room_b = 0;  ///< indices into rooms
    world::Point centre;         ///< on the wall's centre line
    bool vertical_wall = false;  ///< the wall runs along y (the robot crosses along x)
    double clear_width = 0;      ///< between the wall faces
    bool narrow = false;         ///< drawn from the narrow range
  };
  /// A furniture obstacle.
  struct Furniture {
    std::string name;        ///< the obstacle's `name:` (kind and number, e.g. bed_3)
    std::string kind;        ///< bed, desk, cabinet, shelf, table, corner_desk, bench
    int room = 0;            ///< index into rooms
    world::Polygon polygon;  ///< as written
  };
  /// A region of the map.
  struct Region {
    std::string name;        ///< the proposition
    std::string kind;        ///< room, doorway (overlaps two rooms) or suite (two rooms)
    world::Polygon polygon;  ///< as written
    std::vector<int> rooms;  ///< rooms it covers or overlaps
  };
  /// A prior object instance.
  struct Instance {
    std::string id;            ///< unique id
    std::string object_class;  ///< its class
    world::Point position;     ///< as written
    double radius = 1;         ///< interaction radius
    bool movable = false;      ///< `movable:`
    int room = 0;              ///< the room it stands in
  };

  std::uint64_t seed = 0;                     ///< the seed it was generated from
  Topology topology = Topology::kSplit;       ///< kSplit or kCorridor
  world::Box2 bounds;                         ///< the map's bounds (the outer walls' centre lines)
  double wall_thickness = 0.15;               ///< the map's wall thickness
  double footprint_radius = 0.35;             ///< the robot's footprint
  std::vector<Room> rooms;                    ///< every room, R1 first
  std::vector<Door> doors;                    ///< every door
  std::vector<Furniture> furniture;           ///< every obstacle
  std::vector<Region> regions;                ///< rooms first, then doorway and suite regions
  std::vector<Instance> instances;            ///< prior instances, file order
  std::vector<std::string> declared_classes;  ///< classes with no prior instance
  world::Pose2 start;                         ///< the start pose
  int start_room = 0;                         ///< the room the start is in

  /// The index of the room whose box contains p (the first such), or -1.
  int room_at(world::Point p) const;
};

/// A generated map: the file's text and what it contains.
struct GeneratedMap {
  std::string yaml;    ///< the text of a vrpc-map file
  MapSummary summary;  ///< the same map as data
};

/// Generates the map of `seed`. Deterministic: the same seed and options
/// give byte-identical text (on every platform: no std distributions, no
/// unordered containers). Every room is reachable from the start for the
/// footprint, every prior instance has a reachable footprint position within
/// its interaction radius, and the map loads with no diagnostic. Throws
/// std::invalid_argument for inconsistent options (e.g. a narrow door the
/// footprint cannot pass).
GeneratedMap generate_map(std::uint64_t seed, const MapOptions& options = {});

/// The name of a topology ("split", "corridor", "any").
const char* topology_name(Topology t);

}  // namespace vrpc::gen
