// `rearrange generate` and `rearrange check`: instance files.
#include <iostream>

#include "cli.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf::cli {
namespace {

const char* kGenerateUsage =
    "rearrange generate --objects N --seed K --out FILE [--scene FILE] [--json]\n"
    "  Draws an instance (starts by the scene's sampling rule, goals by its layout) and writes it.";

int generate(int argc, char** argv) {
  const Args args(argc, argv, {"objects", "seed", "out", "scene"}, {"json"});
  if (!args.has("objects") || !args.has("out")) throw UsageError("--objects and --out are required");
  const Scene scene = loadConfig(args.text("scene", defaultScenePath())).scene;
  const Instance inst = generateInstance(scene, args.integer("objects", 0), args.integer("seed", 1));
  saveInstance(inst, args.text("out"));
  if (args.flag("json"))
    std::cout
        << Json().add("objects", inst.size()).add("seed", args.integer("seed", 1)).add("out", args.text("out")).str()
        << "\n";
  else
    std::cerr << "wrote " << inst.size() << " objects to " << args.text("out") << "\n";
  return 0;
}

const char* kCheckUsage =
    "rearrange check --instance FILE [--scene FILE] [--json]\n"
    "  Loads an instance and validates it against the scene (inside the shelf, no overlaps,\n"
    "  goals on grid cells, unique ids). Exit 0 when valid, 1 with the reason otherwise.";

int check(int argc, char** argv) {
  const Args args(argc, argv, {"instance", "scene"}, {"json"});
  if (!args.has("instance")) throw UsageError("--instance is required");
  const Scene scene = loadConfig(args.text("scene", defaultScenePath())).scene;
  const Instance inst = loadInstance(args.text("instance"), scene);
  if (args.flag("json"))
    std::cout << Json().add("valid", true).add("objects", inst.size()).str() << "\n";
  else
    std::cerr << args.text("instance") << ": valid, " << inst.size() << " objects\n";
  return 0;
}

const Register kGenerate({"generate", "draw an instance from (objects, seed) into a file", kGenerateUsage, generate});
const Register kCheck({"check", "validate an instance file against the scene", kCheckUsage, check});

}  // namespace
}  // namespace shelf::cli
