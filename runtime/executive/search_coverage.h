// Searching a region for an object: which of its floor has been in the
// camera's view, how much of it could be, and where to look from next.
//
// The floor of a region is the set of NavGrid cells (0.1 m, the executive's
// grid, so cell indices are shared) inside the region polygon that no map
// solid covers: where an object could stand. observe() marks floor cells
// *seen* from real camera frames (depth decides what occludes, so people and
// objects the map does not know hide the floor too). A region's *observable*
// floor is what a full turn from some cell where the robot may stand could
// show, by ray casting against the map and the known solid objects within
// the effective detection range; the fraction seen is measured against it.
// next_viewpoint() picks, greedily, the candidate viewpoint with the most new
// observable floor per metre of travel (plus a fixed cost per viewpoint, the
// look-around); the region is searched when the fraction reaches the target
// (0.95) or no candidate adds area.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/world/world.h"
#include "runtime/executive/nav_grid.h"
#include "runtime/perception/frame.h"

namespace vrpc::executive {

/// The parameters of region search. The defaults follow the scenario
/// defaults (backends::CameraModel: 320 px, 60° hfov so f = 277 px, 0.3 m up,
/// 0.25 m ahead of the base centre, level; backends::DetectorModel: 16 px,
/// 2 px box jitter) and the smallest default object shape (a bottle,
/// 0.08 m wide, 0.25 m tall).
struct CoverageParams {
  /// Effective detection range, metres from the viewpoint (model) or the
  /// camera (observe()). A floor cell farther than this does not count as
  /// seen even if the depth reaches it: detection_range(277 px, 0.08 m,
  /// 0.25 m, 16 px, 5 px) = 4.4 m, where the bottle is 5 px wide (2.5 σ of
  /// the detector's box jitter) and 74 px in all; at the camera's 8 m
  /// depth limit it is under 3 px wide and its jittered box is mostly background.
  double range = 4.5;
  /// Metres from the viewpoint's centre within which a full turn shows no
  /// floor (model only): the camera is 0.25 m ahead of the centre and its
  /// lowest row (23.4° below the horizon) reaches `occluder_height` at
  /// (0.3 − 0.1) / tan 23.4° = 0.46 m, so 0.71 m. observe() computes its own
  /// near limit per column from the frame.
  double near = 0.7;
  /// The fraction of a region's observable floor that must be seen before
  /// the region counts as searched.
  double target_fraction = 0.95;
  /// Metres above the floor: a depth return higher than this occludes the
  /// floor behind it, and a floor cell is seen when the point this high
  /// above it is in the image (an object of interest is at least this tall).
  double occluder_height = 0.10;
  /// Metres: the camera's height above the floor the robot stands on; the
  /// floor under a frame is at camera z − camera_height.
  double camera_height = 0.30;
  /// Metres between candidate viewpoints: one candidate per square block of
  /// this side (the allowed, reachable cell nearest the block's centre, so
  /// narrow doorways keep theirs).
  double candidate_spacing = 0.4;
  /// Metres of travel a viewpoint costs besides its travel: next_viewpoint()
  /// maximizes new area / (travel + viewpoint_cost), so a candidate at the
  /// robot's feet does not win by a near-zero denominator. (Area per second
  /// would be v·T_turn ≈ 0.8 m/s · 5.7 s = 4.6 m; bench_search_coverage
  /// finds 0.5 to 10 m within 7 % of each other in total search time on the
  /// shipped maps, and the largest new area alone 18 % slower than 2 m.)
  double viewpoint_cost = 2.0;
  /// Square metres: candidates that would add less new floor are not worth a
  /// visit (next_viewpoint() returns nothing when none adds more).
  double min_new_area = 0.05;
};

/// The effective detection range of an object `width` × `height` metres
/// for a camera of focal length `focal_px` pixels, a detector that needs
/// `min_box_pixels` visible pixels and `min_width_px` pixels of width:
/// min(focal·width/min_width_px, focal·√(width·height/min_box_pixels)).
double detection_range(double focal_px, double width, double height, int min_box_pixels,
                       double min_width_px);

/// A disc that blocks the view in the model (a known solid object: a bin, a
/// cabinet perception found, a resting person).
struct ViewBlocker {
  world::Point centre;  ///< metres
  double radius = 0;    ///< metres, not inflated
};

/// Where the robot may stand while searching, and what blocks the view
/// besides the map. A cell is a *stand cell* when NavGrid::free(cell), no
/// model solid covers it (map solids, stairs, blockers), and `allowed`
/// (empty: every cell) accepts it. The executive restricts `allowed` as the
/// mission requires (`G !C`: never in C) and may fold reachability into it.
struct Standing {
  std::function<bool(int cell)> allowed;  ///< on NavGrid cell indices
  std::vector<ViewBlocker> blockers;      ///< known solid objects
};

/// A viewpoint next_viewpoint() proposes: go there, turn once in place.
struct Viewpoint {
  int cell = -1;        ///< NavGrid cell
  world::Point point;   ///< its centre
  double new_area = 0;  ///< m² of observable floor not yet seen that a turn there shows (model)
  double travel = 0;    ///< metres, the travel cost given for the cell
  double score = 0;     ///< new_area / (travel + viewpoint_cost)
};

/// The coverage of one region.
struct RegionCoverage {
  int floor_cells = 0;       ///< floor cells in the region
  int observable_cells = 0;  ///< of them, visible from a stand cell (model)
  int seen_cells = 0;        ///< of the observable ones, seen
  /// seen / observable; 1 when nothing is observable (nothing more can be seen).
  double fraction = 1;
  double cell_area = 0.01;  ///< m² per cell
};

/// Region search bookkeeping over a map, on the NavGrid's cells.
///
/// Visibility model (observability, viewpoints, observe_turn()): from a
/// point, rays in every direction (one per half cell of arc at the range:
/// 566 at 4.5 m) walk the grid cell by cell and stop at the first *model
/// solid* cell: a map solid (a cell the centre of any of whose four 0.05 m
/// quarters lies in a wall, an obstacle or a blocked occupancy cell, so
/// 5 cm thin walls are solid), a stairs area (its
/// floor is at another height) or a cell whose centre is within a blocker's
/// radius; cells crossed with their mid-crossing distance in [near, range]
/// are visible. Floor cells are the region's cells that are not model
/// solids of the map or stairs.
///
/// A region's observable floor: its floor cells, outside every blocker,
/// from which the reverse rays reach a stand cell at a distance in [near,
/// range] (the same rays, so the relation is symmetric up to the ray
/// pattern). Seen cells count toward the fraction only when observable.
///
/// Not thread-safe: the const queries fill caches.
class SearchCoverage {
 public:
  /// Rasterizes `world`'s solids, stairs and regions on `grid`'s cells.
  /// `grid` must outlive this object. Standing starts as every free cell,
  /// no blockers.
  SearchCoverage(const world::World& world, const NavGrid& grid, CoverageParams params = {});

  /// The parameters.
  const CoverageParams& params() const { return params_; }
  /// Changes the target fraction (a second, thorough pass uses 1: every
  /// observable cell, until no viewpoint adds min_new_area).
  void set_target_fraction(double f) { params_.target_fraction = f; }
  /// The grid.
  const NavGrid& grid() const { return grid_; }

  /// Replaces the standing (the allowed predicate and the blockers); the
  /// observable floor and the candidates are recomputed on the next query.
  /// Seen cells and visited viewpoints are kept.
  void set_standing(Standing standing);

  /// Marks seen the floor cells `frame` shows; returns how many were not
  /// seen before. Per image column (an azimuth on the floor, exact for a
  /// level camera): the horizontal ray from the camera is clear up to the
  /// nearest depth return more than occluder_height above the floor (the
  /// floor is camera z − camera_height), or up to `range` (and the depth
  /// limit) when none is, and stops at map solids; floor cells whose
  /// crossing lies between the column's near and far limits (where the point
  /// occluder_height above the floor is inside the image) and that clear
  /// distance are seen. Does nothing for a camera looking nearly straight
  /// up or down.
  int observe(const perception::Frame& frame);
  /// Marks seen what a full turn at `at` shows in the visibility model
  /// (blockers included); returns how many floor cells were new. For tests,
  /// benchmarks and backends without a camera; the executive uses observe().
  int observe_turn(world::Point at);

  /// The coverage of region `region` (a map region name; throws
  /// std::invalid_argument for another name).
  RegionCoverage coverage(const std::string& region) const;
  /// coverage(region).fraction.
  double fraction_seen(const std::string& region) const { return coverage(region).fraction; }
  /// Whether the region's fraction seen reached the target.
  bool region_searched(const std::string& region) const {
    return fraction_seen(region) >= params_.target_fraction;
  }

  /// The next viewpoint for searching `region`: among the candidates (one
  /// stand cell per candidate_spacing block within range of the region's
  /// box, with a finite `travel`, not visited), the one with the largest
  /// new_area / (travel + viewpoint_cost), where new_area is the region's
  /// observable floor not yet seen that a full turn there shows. `travel`
  /// holds metres per NavGrid cell, infinity where unreachable (usually
  /// NavGrid::distance_field from the robot). Nothing when the region is
  /// searched or no candidate adds min_new_area. The candidates are chosen
  /// (with the reachability of `travel`) at the first call after
  /// construction or set_standing().
  std::optional<Viewpoint> next_viewpoint(const std::string& region,
                                          const std::vector<double>& travel) const;
  /// Square metres of `region`'s observable floor not yet seen that a full
  /// turn at NavGrid cell `cell` shows in the model (Viewpoint::new_area
  /// when it was proposed): while travelling to a viewpoint, observe() may
  /// see its floor on the way, and the executive may give the viewpoint up
  /// (mark_visited) once this falls below min_new_area.
  double new_area(const std::string& region, int cell) const;
  /// Records that the look-around at viewpoint cell `cell` of `region`'s
  /// search is done (or was given up): next_viewpoint() no longer proposes
  /// candidates within candidate_spacing / 2 of it, even when what it was
  /// to show is still unseen (the model missed an occluder), so a search
  /// ends after finitely many viewpoints.
  void mark_visited(const std::string& region, int cell);

  /// Forgets what was seen in `region` (its floor cells: overlapping regions
  /// lose them too) and its visited viewpoints.
  void reset(const std::string& region);
  /// Forgets the region's visited viewpoints, keeping what was seen (a
  /// second pass may look again from where a person stood in the way).
  void forget_visited(const std::string& region);
  /// Forgets everything seen and visited.
  void reset_all();

  /// Whether NavGrid cell `cell` is floor (of any region or none).
  bool floor(int cell) const { return floor_[cell] != 0; }
  /// Whether NavGrid cell `cell` has been seen.
  bool seen(int cell) const { return seen_[cell] != 0; }
  /// The seen floor cells of `region`, ascending NavGrid indices (for drawing).
  std::vector<int> seen_cells(const std::string& region) const;
  /// The observable floor cells of `region`, ascending NavGrid indices.
  std::vector<int> observable_cells(const std::string& region) const;
  /// Whether `cell` is visible from `from` in the visibility model.
  bool visible(world::Point from, int cell) const;

 private:
  struct Candidate {
    int cell = -1;
    std::vector<int> sees;  // indices into the region's floor list, observable only
  };
  struct RegionState {
    std::string name;
    std::vector<int> floor;                  // NavGrid cells, ascending
    int bi0 = 0, bj0 = 0, bi1 = 0, bj1 = 0;  // the region's floor box, cells (inclusive)
    std::vector<int> visited;                // viewpoint cells
    // Caches for the current standing.
    bool have_observable = false;
    std::vector<std::uint8_t> observable;  // per floor index
    int observable_count = 0;
    bool have_candidates = false;
    std::vector<Candidate> candidates;
  };

  int region_index(const std::string& name) const;
  void ensure_observable(RegionState& r) const;
  void ensure_candidates(RegionState& r, const std::vector<double>& travel) const;
  /// Calls f(cell, t_mid) for the cells the ray from (px, py) (cell units)
  /// along unit (dx, dy) crosses up to t_max cells; stops when f returns false.
  template <class F>
  void walk(double px, double py, double dx, double dy, double t_max, F&& f) const;
  /// Calls f(cell) for each cell visible from cell-unit point (px, py) in
  /// the model (possibly more than once); f returns false to stop everything.
  /// Rays whose segment misses the box [bx0, bx1] × [by0, by1] (cells) are skipped.
  template <class F>
  void cast_turn(double px, double py, F&& f, double bx0 = -1e18, double by0 = -1e18,
                 double bx1 = 1e18, double by1 = 1e18) const;

  const NavGrid& grid_;
  CoverageParams params_;
  int w_ = 0, h_ = 0;
  double res_ = 0.1;
  world::Point origin_;
  std::vector<std::uint8_t> solid_;   // map solids (observe() and the model)
  std::vector<std::uint8_t> stairs_;  // stairs areas (model only)
  std::vector<std::uint8_t> floor_;
  std::vector<std::uint8_t> block_;  // model solids: solid_ | stairs_ | blockers
  std::vector<std::uint8_t> stand_;  // stand cells
  std::vector<std::uint8_t> seen_;
  std::vector<world::Point> rays_;  // unit directions of a full turn
  Standing standing_;
  mutable std::vector<RegionState> regions_;
};

}  // namespace vrpc::executive
