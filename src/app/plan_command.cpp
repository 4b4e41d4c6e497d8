// `penumbra plan`: prints the passes a scene calls for with the given method, and why.
#include <cstdio>

#include "app/commands.h"
#include "scene/load.h"
#include "shadow/plan.h"

namespace penumbra::app {

CLI::App* addPlanCommand(CLI::App& cli, RenderOptions& o) {
  CLI::App* c = cli.add_subcommand("plan", "print the render plan: passes, why each, their inputs");
  c->add_option("scene", o.scene, "scene file (.json, .gltf, .glb)")->required();
  addShadowOptions(*c, o);
  return c;
}

int runPlan(RenderOptions& o) {
  finishShadowOptions(o);
  scene::Scene scene = scene::loadScene(o.scene);
  checkLightIndices(o, scene.lights.size());
  shadow::RenderPlan plan = shadow::makePlan(scene, o.shadow);
  std::printf("%s", shadow::formatPlan(plan, scene, o.shadow).c_str());
  return 0;
}

}  // namespace penumbra::app
