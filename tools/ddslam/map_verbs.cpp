// `ddslam map` (see map_verbs.hpp). Exit codes: 0 done, 1 the save failed or nobody answered,
// 2 bad usage, 3 an unreadable input file.
#include "map_verbs.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "cli_node.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory.hpp"
#include "grid/map_image.hpp"
#include "run/map_save_client.hpp"
#include "runtime/component.hpp"
#include "transport/node.hpp"
#include "verb_table.hpp"

namespace ddslam::cli {
namespace {

// What `ddslam map save` sends.
struct SaveOptions {
  std::string mode;  // empty: the server's configured mode
  double timeout_s = 30;
};

int Save(CliArgs& args) {
  SaveOptions o;
  o.mode = args.Value("--mode").value_or("");
  o.timeout_s = args.Number("--timeout-s", 30.0);
  if (!o.mode.empty()) grid::ParseMapMode(o.mode);  // reject a bad mode before any DDS entity
  std::vector<char*> rest = args.Rest();
  return RunComponent<SaveOptions>(
      static_cast<int>(rest.size()), rest.data(),
      {"ddslam map save",
       "Asks the map server to save its newest map as PREFIX.yaml + PREFIX.pgm and waits for the reply. "
       "Flags: --mode trinary|scale|raw, --timeout-s T.",
       "PREFIX",
       [&](const ConfigTree&) {
         SaveOptions loaded = o;
         return loaded;
       },
       [](SaveOptions& options, ComponentContext& context) {
         if (context.arguments().size() != 1) throw ConfigError("expected one PREFIX");
         CliNode cli(context);
         transport::Node& node = cli.node();
         std::string why;
         const auto answer = run::RequestMapSave(
             node, context.arguments().front(), options.mode,
             std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(options.timeout_s)),
             why);
         if (!answer) {
           std::cerr << "ddslam map save: " << why << " (waited " << options.timeout_s << " s)\n";
           return kExitFailure;
         }
         if (!answer->success()) {
           std::cerr << "ddslam map save: " << answer->message() << "\n";
           return kExitFailure;
         }
         std::cout << answer->yaml_path() << "\n" << answer->image_path() << "\n";
         return kExitOk;
       }});
}

int Info(CliArgs& args) {
  const auto files = args.Positional();
  if (files.size() != 1) throw std::invalid_argument(UsageLine("map", "info"));
  const grid::MapMetadata m = grid::LoadMapMetadata(files[0]);
  const grid::OccupancyMap map = grid::LoadMap(files[0]);
  size_t free = 0, occupied = 0, unknown = 0;
  for (int8_t v : map.data) (v < 0 ? unknown : v >= 50 ? occupied : free)++;
  std::printf(
      "%s\n  image: %s (%d x %d cells, %s)\n  resolution: %.4f m (%.2f x %.2f m)\n"
      "  origin: [%.3f, %.3f, %.4f]\n  thresholds: occupied %.3f, free %.3f%s\n"
      "  cells: %zu free, %zu occupied, %zu unknown\n",
      files[0].c_str(), m.image_path.c_str(), map.width, map.height, grid::MapModeName(m.mode).c_str(),
      map.resolution_m, map.width * map.resolution_m, map.height * map.resolution_m, map.origin.x_m, map.origin.y_m,
      map.origin.yaw_rad, m.occupied_thresh, m.free_thresh, m.negate ? ", negated" : "", free, occupied, unknown);
  return kExitOk;
}

int Png(CliArgs& args) {
  const auto trajectory_path = args.Value("--trajectory");
  const auto landmarks_path = args.Value("--landmarks");
  grid::PictureOptions options;
  options.scale = static_cast<int>(args.Integer("--scale", 0, 0, 16));  // 0: at least 800 pixels long
  options.margin_m = args.Number("--margin-m", options.margin_m);
  options.crop = !args.Flag("--whole");
  if (!(options.margin_m >= 0)) throw std::invalid_argument("--margin-m must be >= 0");
  const auto files = args.Positional();
  if (files.size() != 2) {
    throw std::invalid_argument(UsageLine("map", "png"));
  }
  const grid::OccupancyMap map = grid::LoadMap(files[0]);
  grid::PictureOverlays overlays;
  if (trajectory_path) {
    for (const auto& p : eval::ReadTum(*trajectory_path)) overlays.trajectory.push_back({p.pose.x_m, p.pose.y_m});
  }
  if (landmarks_path) {
    for (const auto& [id, p] : eval::ReadLandmarks(*landmarks_path)) overlays.landmarks.push_back(p);
  }
  const grid::RgbImage image = grid::RenderMapPicture(map, overlays, options);
  grid::WritePng(files[1], image);
  std::printf("%s: %d x %d pixels\n", files[1].c_str(), image.width, image.height);
  return kExitOk;
}

}  // namespace

// Dispatch (verb_table.cpp) has answered --help and checked that argv[1] is a verb of the table.
int MapMain(int argc, char** argv) {
  const std::string verb = argv[1];
  CliArgs args(argc - 1, argv + 1);
  try {
    if (verb == "save") return Save(args);
    if (verb == "info") return Info(args);
    if (verb == "png") return Png(args);
    std::cerr << "ddslam map: unknown verb '" << verb << "'\n";
    PrintGroupUsage(*FindVerb("map"));
    return kExitConfig;
  } catch (const grid::MapIoError& e) {
    std::cerr << "ddslam map " << verb << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam map " << verb << ": " << e.what() << "\n";
    return kExitConfig;
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam map " << verb << ": " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace ddslam::cli
