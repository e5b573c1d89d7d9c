// vrpc dataset: render the detector's training data (runtime/backends/dataset_generator.h) from
// maps' MuJoCo scenes into a darknet data set directory, atomically.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "compiler/cli/cli.h"
#include "compiler/common/progress.h"
#include "compiler/world/map_loader.h"
#include "runtime/backends/dataset_generator.h"

namespace vrpc::cli {
namespace {

struct DatasetCliOptions {
  std::string out;
  std::vector<std::string> maps;
  int images = 4000;
  double val = 0.15;
  std::uint64_t seed = 1;
};

std::string final_dir_of(const std::string& out) {
  return std::filesystem::absolute(out).lexically_normal().string();
}

int run_dataset(const DatasetCliOptions& o, const GlobalOptions& g) {
  namespace fs = std::filesystem;
  if (o.images < 1 || o.images > 1000000) {
    print_error("bad --images " + std::to_string(o.images) + " (valid: 1 to 1000000)");
    return kError;
  }
  if (!(o.val >= 0 && o.val < 1)) {
    print_error("bad --val " + std::to_string(o.val) + " (valid: 0 <= F < 1)");
    return kError;
  }
  std::error_code ec;
  if (fs::exists(o.out, ec)) {
    print_error("'" + o.out + "' exists; give a new directory");
    return kError;
  }
  std::vector<world::Map> maps;
  for (const std::string& path : o.maps) {
    world::MapParse mp = world::load_map_file(path);
    if (!mp.map) {
      print_diagnostics(mp.diags, g);
      return kError;
    }
    maps.push_back(std::move(*mp.map));
  }
  backends::DatasetOptions dop;
  dop.images = o.images;
  dop.validation_fraction = o.val;
  dop.seed = o.seed;
  dop.list_root = final_dir_of(o.out);
  const fs::path final_dir = dop.list_root;
  const fs::path tmp = final_dir.parent_path() / (final_dir.filename().string() + ".partial");
  fs::remove_all(tmp, ec);
  try {
    ProgressBar bar("dataset");
    const backends::DatasetSummary s = backends::generate_dataset(
        maps, tmp.string(), dop,
        [&](int done) { bar.update(static_cast<double>(done) / o.images, std::to_string(done)); });
    bar.finish();
    fs::rename(tmp, final_dir);
    std::printf("dataset: %d training and %d held-out images in %s (%.1f ms a render)\n",
                s.train_images, s.validation_images, final_dir.c_str(), s.render_ms);
    std::printf("boxes:");
    for (std::size_t c = 0; c < dop.classes.size(); ++c)
      std::printf(" %s %d", dop.classes[c].c_str(), s.boxes_per_class[c]);
    std::printf("\n");
  } catch (const std::exception& e) {
    fs::remove_all(tmp, ec);
    print_error(e.what());
    return kError;
  }
  return kOk;
}

}  // namespace

Action register_dataset(CLI::App& app, const GlobalOptions& g) {
  auto opts = std::make_shared<DatasetCliOptions>();
  app.add_option("-o,--out", opts->out, "new directory for the data set")->required();
  app.add_option("--map", opts->maps, "map file(s) whose scenes are rendered (repeatable)")
      ->required();
  app.add_option("--images", opts->images, "images in all (default 4000)");
  app.add_option("--val", opts->val, "held-out fraction (default 0.15)");
  app.add_option("--seed", opts->seed, "seed (default 1)");
  return [opts, &g] { return run_dataset(*opts, g); };
}

}  // namespace vrpc::cli
