// The pipeline accepts generated maps as it accepts a user's: written into a
// directory, a mission over their region names compiles on them through
// `vrpc compile`'s passes and the independent verifier accepts the bundle
// (which records the map's path and hash).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "compiler/bundle/bundle.h"
#include "compiler/pipeline/compile.h"
#include "tests/support/generated_files.h"
#include "verify/bundle_check.h"

namespace vrpc::gen {
namespace {

TEST(GeneratedPipeline, RoomMissionsCompileAndVerify) {
  namespace fs = std::filesystem;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::string dir = (fs::temp_directory_path() /
                       ("vrpc_gen_pipeline_" + std::to_string(::getpid())) / std::to_string(seed))
                          .string();
    GeneratedMap m = generate_map(seed);
    GeneratedWorld w = generate_world(m, seed);
    GeneratedFiles f = write_generated(dir, m, &w);
    // The first room and the last, as `G F R1 & G F R3` on the hospital.
    std::string last = m.summary.rooms.back().name;
    std::string spec = dir + "/rooms.mission";
    std::ofstream(spec) << "mission gen\nmap \"map.yaml\"\ntask G F R1 & G F " << last << "\n";
    pipeline::CompileOptions o;
    o.spec_path = spec;
    o.params.seed = seed;
    o.termination = {8000, 30};
    pipeline::CompileResult r = pipeline::compile(o);
    ASSERT_EQ(r.outcome, pipeline::Outcome::kBundle) << render_to_string(r.diags) << r.explanation;
    EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
    std::string path = dir + "/rooms.bundle.json";
    bundle::write_bundle(path, *r.bundle);
    verify::BundleCheck vc = verify::verify_bundle_file(path, spec, f.map);
    ASSERT_TRUE(vc.verdict) << render_to_string(vc.diags);
    std::string bad;
    for (const std::string& x : vc.verdict->violations) bad += x + "\n";
    EXPECT_TRUE(vc.verdict->ok()) << bad;
  }
  std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                              ("vrpc_gen_pipeline_" + std::to_string(::getpid())));
}

}  // namespace
}  // namespace vrpc::gen
