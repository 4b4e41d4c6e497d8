// `penumbra render`: a still, headless, to EXR or PNG, with optional timing statistics and --expect.
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/cpu_shadow.h"
#include "app/output_paths.h"
#include "app/stats_json.h"
#include "app/tiles.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/percentile.h"
#include "core/timer.h"
#include "gpu/debug.h"
#include "gpu/timing.h"
#include "platform/context.h"
#include "raytrace/coherence_sampler.h"
#include "render/renderer.h"
#include "scene/load.h"

namespace penumbra::app {

CLI::App* addRenderCommand(CLI::App& cli, RenderOptions& o) {
  CLI::App* c = cli.add_subcommand("render", "render a still headless (EGL) to an EXR or PNG file");
  c->add_option("scene", o.scene, "scene file (.json, .gltf, .glb)")->required();
  c->add_option("--out", o.out, "output image: FILE.exr or FILE.png")->required();
  c->add_option("--output", o.outputName, "color | attenuation (ATT of light --light) | irradiance-ratio")
      ->check(CLI::IsMember({"color", "attenuation", "irradiance-ratio"}))->capture_default_str();
  c->add_option("--light", o.light, "the light whose shadow factor --output attenuation / irradiance-ratio writes")
      ->check(integerIn(0, 1000000))->capture_default_str();
  c->add_option("--width", o.width, "image width (pixels)")->check(integerIn(1, 16384))->capture_default_str();
  c->add_option("--height", o.height, "image height (pixels)")->check(integerIn(1, 16384))->capture_default_str();
  c->add_option("--frames", o.frames, "frames to render; timings report their median")
      ->check(integerIn(1, 10000))->capture_default_str();
  c->add_option("--stats", o.statsPath, "write timings and passes as JSON");
  c->add_flag("--compare-brute-force", o.compareBruteForce,
              "cbrt: also trace every cell with the same tracer and put the measured speed-up in --stats "
              "(brute_force); doubles the work or more");
  c->add_option_function<std::string>("--tile", [&o](const std::string& v) { o.tile = v; },
                 "I/N: write only tile I (1..N) of N, a band of whole rows, as an EXR that `penumbra merge` joins "
                 "with the others; the same pixels as the whole image");
  addShadowOptions(*c, o);
  c->add_option("--background", o.background,
                 "R,G,B (linear): composite the colour output over it, opaque (default: black, A = coverage)")
      ->expected(3)->delimiter(',')->check(numberIn(0.0, 1e6));
  addExpectOptions(*c, o);
  return c;
}

namespace {

void writeImage(const std::string& path, const Image& img, OutputKind kind) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".exr") {
    writeExr(path, img);
  } else {
    writePng(path, img, kind == OutputKind::kColor ? PngEncoding::kSrgbColor : PngEncoding::kLinearGrey);
  }
}

// Rows [begin, end) of `img`.
Image rowsOf(const Image& img, int begin, int end) {
  Image out(img.width(), end - begin, img.channels());
  for (int y = begin; y < end; ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channelCount(); ++c) out.at(x, y - begin, c) = img.at(x, y, c);
  return out;
}

}  // namespace

int runRender(RenderOptions& o) {
  finishShadowOptions(o);
  std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext != ".exr" && ext != ".png") throw InputError(o.out + ": --out must end in .exr or .png");
  const TileSpec tile = o.tile ? parseTile(*o.tile) : TileSpec{};  // given empty: refused, not the whole image
  if (tile.count > 0 && ext != ".exr") throw InputError(o.out + ": --tile writes an EXR (penumbra merge joins them)");
  if (tile.count > 0 && !o.expectPath.empty()) throw InputError("--tile: --expect compares whole images (merge first)");
  // A tile's rows: bands of the coherent tracer's scan tiles, so each pixel is traced as in the
  // whole image.
  const RowRange rows = tile.count > 0 ? tileRows(o.height, tile, raytrace::CoherenceSettings{}.tileSize)
                                       : RowRange{0, o.height};
  // Offline stills in EXR get a PNG preview beside them (not a tile: merge the tiles first).
  const bool preview = shadow::isCpuMethod(o.shadow.method) && ext == ".exr" && tile.count == 0;
  const std::string previewPath = std::filesystem::path(o.out).replace_extension(".preview.png").string();
  std::vector<OutputFile> outputs = {{"--out", o.out}};
  if (preview) outputs.push_back({"the preview beside --out", previewPath});
  if (!o.statsPath.empty()) outputs.push_back({"--stats", o.statsPath});
  checkExpectOptions(o);
  for (const OutputFile& f : expectOutputs(o)) outputs.push_back(f);
  // Fail before any work, not after: every output can be written and clobbers nothing, the
  // golden --expect reads included.
  std::vector<std::string> inputs = expectInputs(o);
  inputs.push_back(o.scene);
  checkOutputFiles(outputs, inputs);
  Stopwatch total;
  RunStats stats;
  stats.method = shadow::methodName(o.shadow.method);
  stats.width = o.width;
  stats.height = o.height;
  stats.scenePath = o.scene;

  Stopwatch load;
  scene::Scene scene = scene::loadScene(o.scene);
  stats.loadMs = load.elapsedMs();
  stats.triangles = scene.triangleCount();
  stats.lights = scene.lights.size();
  checkOutputFiles(outputs, scene.files);  // nor any model, buffer or image it read
  checkLightIndices(o, scene.lights.size());

  auto context = platform::createHeadlessContext();
  gpu::enableDebugOutputIfRequested();
  stats.device = gpu::contextDescription();
  stats.clock = gpu::gpuClockName();
  render::Renderer renderer(scene);
  renderer.setSettings(o.shadow);
  renderer.setShadowOutputLight(o.light);
  renderer.setView(scene.camera, o.width, o.height);  // no precompute for a light out of view

  const OutputKind kind = o.output();
  Image shadowImage, raysImage;
  std::vector<Image> lightFactors;  // CPU methods: per light
  if (shadow::isCpuMethod(o.shadow.method)) {
    CpuShadowResult cpu = computeCpuShadow(scene, renderer, o.shadow, scene.camera, o.width, o.height,
                                           kind == OutputKind::kIrradianceRatio, o.compareBruteForce, o.light,
                                           rows.begin, rows.end);
    stats.precomputeMs = cpu.precomputeMs;
    stats.frameMs.push_back(cpu.traceMs);
    stats.extra = cpu.stats;
    shadowImage = cpu.factor;
    raysImage = cpu.rays;
    lightFactors = cpu.factors;
    renderer.renderFrame(scene.camera, o.width, o.height);
  } else {
    stats.precomputeMs = gpu::timeGpuMs([&] { renderer.precompute(); });
    renderer.renderFrame(scene.camera, o.width, o.height);  // warm-up: shader compile, allocation
    for (int k = 0; k < o.frames; ++k)
      stats.frameMs.push_back(gpu::timeGpuMs([&] { renderer.renderFrame(scene.camera, o.width, o.height); }));
    stats.precomputeViewsMs = renderer.precomputeTimings().viewsMs;
    stats.precomputeMergeMs = renderer.precomputeTimings().mergeMs;
    // "lam": the first LAM's (light 0's in a one-light scene); "lams": per light, null
    // for a light without one.
    auto faceResolutions = [](const render::Lam& lam) {
      nlohmann::json r = nlohmann::json::array();
      for (int f = 0; f < lam.faceCount(); ++f) r.push_back(lam.faceResolution(f));
      return r;
    };
    auto lamJson = [&](const render::Lam& lam) {
      const render::LamStats& ls = lam.stats();
      return nlohmann::json{{"views", ls.viewsTotal},         {"faces", ls.faces},
                            {"resolution", lam.config().resolution}, {"face_resolutions", faceResolutions(lam)},
                            {"samples", lam.config().samples},
                            {"layers_mean", ls.layersMean},   {"layers_max", ls.layersMax},
                            {"layers_used", ls.layersUsed},   {"bytes", ls.bytes},
                            {"scratch_bytes", ls.scratchBytes}, {"fallback_bytes", ls.fallbackBytes},
                            {"views_ms", ls.viewsMs},         {"merge_ms", ls.mergeMs}};
    };
    if (const render::Lam* lam = renderer.lam()) stats.extra["lam"] = lamJson(*lam);
    nlohmann::json lams = nlohmann::json::array();
    for (size_t l = 0; l < scene.lights.size(); ++l) {
      const render::Lam* lam = renderer.lam(static_cast<int>(l));
      lams.push_back(lam ? lamJson(*lam) : nlohmann::json(nullptr));
    }
    stats.extra["lams"] = lams;
    // Pixels of the last frame the LAM lookup answered from the resident views (no layer matched).
    if (renderer.plan().runsLamPrecompute()) stats.extra["lam_fallback_pixels"] = renderer.lamFallbackPixels();
    stats.extra["epsilon_m"] = renderer.epsilonMetres();
  }
  // Per light: its pass and why, and the faces its views are split into (shadow/light_view.h;
  // empty: no views).
  nlohmann::json faces = nlohmann::json::array(), lightPasses = nlohmann::json::array();
  for (const shadow::LightPlan& lp : renderer.plan().lights) {
    nlohmann::json names = nlohmann::json::array();
    for (const shadow::LightFace& f : lp.faces) names.push_back(shadow::faceName(f.kind));
    faces.push_back(names);
    lightPasses.push_back({{"pass", shadow::passName(lp.pass)}, {"why", lp.why}, {"samples", lp.samples},
                           {"resolution", lp.resolution}, {"face_resolutions", lp.faceResolutions}});
  }
  stats.extra["light_faces"] = faces;
  stats.extra["light_passes"] = lightPasses;
  stats.frameMedianMs = penumbra::median(stats.frameMs);
  stats.passes = renderer.passLog();

  Image out = kind == OutputKind::kColor ? renderer.readColor()
              : shadowImage.width() > 0   ? shadowImage
                                          : renderer.readShadow();
  if (kind == OutputKind::kColor && o.background.size() == 3)
    compositeOver(out, o.background[0], o.background[1], o.background[2]);
  if (kind == OutputKind::kColor && raysImage.width() > 0 && ext == ".exr") {
    // Offline stills also carry the attenuation (Y: light --light's; with several lights
    // also Y0, Y1, ... one per light, 1 for another light not traced) and the shadow rays per
    // pixel.
    Image full = withChannel(out, shadowImage, "Y");
    if (lightFactors.size() > 1)  // a light not traced: unshadowed where covered
      for (size_t l = 0; l < lightFactors.size(); ++l) full = withChannel(full, lightFactors[l], "Y" + std::to_string(l));
    out = withChannel(full, raysImage, "rays");
  }
  if (!out.allFinite()) throw InternalError("the rendered image holds a non-finite value");
  const auto writeOut = [&](const std::string& tmp) {
    if (tile.count > 0)
      writeExrBand(tmp, rowsOf(out, rows.begin, rows.end), o.height, rows.begin, tileTags(o, tile, scene.files));
    else writeImage(tmp, out, kind);
  };
  // --expect compares the written image before anything is renamed into place: an image that
  // cannot be compared with the golden (size, channels, format) leaves every file as it was.
  ExpectStep expect(o);
  std::vector<FileWrite> files = {{o.out, [&](const std::string& tmp) {
                                     writeOut(tmp);
                                     expect.compareWritten(tmp);
                                   }}};
  Image previewImage;
  if (preview) {
    previewImage = kind == OutputKind::kColor ? renderer.readColor() : out;
    files.push_back({previewPath, [&](const std::string& tmp) {
                       writePng(tmp, previewImage,
                                kind == OutputKind::kColor ? PngEncoding::kSrgbColor : PngEncoding::kLinearGrey);
                     }});
  }
  stats.totalMs = total.elapsedMs();
  if (!o.statsPath.empty()) files.push_back({o.statsPath, [&](const std::string& tmp) { writeStats(tmp, stats); }});
  for (FileWrite& f : expect.files(writeOut)) files.push_back(std::move(f));
  writeAllAtomically(files);  // all of them or none
  std::printf("%s\n", o.out.c_str());
  return expect.finish();
}

}  // namespace penumbra::app
