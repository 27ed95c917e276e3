// foldvr render PROJECT: one conventional frame (perspective or top view) with optional linear depth, or the scene
// coloured by a baked feature-map layer (--layer f|g) with a colour bar legend.
#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/plan_canvas.h"
#include "foldvr/core/scene/view_defaults.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/layer_renderer.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/errors.h"
#include "services/layer_image.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr render PROJECT --out F.png [--size WxH] [--depth D.png] [--layer f|g [--range LO,HI]]\n"
    "                     [--eye x,y,z] [--yaw DEG] [--pitch DEG] [--fov DEG] | [--top [--folded]]\n"
    "  Renders the scene from a virtual camera (default: the first quad's centre at eye height, yaw 0 = looking\n"
    "  along -Z) or, with --top, an orthographic top view of the navigation mesh's area (+x right, +z down).\n"
    "  --depth writes linear depth as a 16-bit PNG in millimetres (0 = nothing drawn).\n"
    "  --size defaults to 640x480.\n"
    "  --layer f|g colours the scene by the baked feature map (run foldvr bake PROJECT first): f = feature\n"
    "  intensity, g = geometric detail, through the viridis colour map (dark blue = LO, yellow = HI), with a\n"
    "  colour bar along the right edge (5 ticks: LO at the bottom, HI at the top) and dark grey where nothing\n"
    "  is drawn. --range LO,HI sets the colour range (default: 0,1 for g; 0 to the 99th percentile of the\n"
    "  non-zero f texels for f). --depth still writes the scene's depth.\n"
    "  --top --folded draws M over the floor plan and, beside it at the same scale, M' inside the physical\n"
    "  space (run foldvr fold PROJECT first).\n"
    "  --redirected --physical x,z,yaw [--quad N] [--no-refinement] renders the redirected frame of a physical head\n"
    "  pose (metres, metres, degrees in P's coordinates): the mapped scene within the geodesic radius of the tracked\n"
    "  virtual position (tracking starts in quad N, default 0); --no-refinement draws the global step only.\n";

std::pair<float, float> parseRange(const std::string& text) {
    const size_t comma = text.find(',');
    try {
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        size_t used = 0;
        const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
        const float lo = std::stof(a, &used);
        if (used != a.size()) throw std::invalid_argument("trailing");
        const float hi = std::stof(b, &used);
        if (used != b.size()) throw std::invalid_argument("trailing");
        if (!(lo < hi)) throw UsageError("--range needs LO < HI, got " + text);
        return {lo, hi};
    } catch (const UsageError&) {
        throw;
    } catch (const std::exception&) {
        throw UsageError("--range needs two numbers LO,HI, got " + text);
    }
}

void setPixel(ImageRGBA8& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = image.at(x, y);
    p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
}

// A vertical viridis bar along the right edge, LO at the bottom, HI at the top, with a 1 px white border and
// 5 tick marks (LO, 25 %, 50 %, 75 %, HI) on its left. Skipped on images too small to hold it.
void drawLegend(ImageRGBA8& image, float lo, float hi) {
    constexpr int kBarWidth = 16, kMargin = 10, kTick = 5;
    const int x0 = image.width - kMargin - kBarWidth, x1 = image.width - kMargin - 1;  // bar interior, inclusive
    const int y0 = std::max(kMargin, image.height / 10), y1 = image.height - 1 - y0;
    if (x0 - kTick - 4 < 0 || y0 - 4 < 0 || y1 - y0 < 8) return;
    // A dark backing panel, so the white border and ticks read over any scene colour.
    for (int y = y0 - 4; y <= y1 + 4; ++y)
        for (int x = x0 - kTick - 4; x <= x1 + 4; ++x) setPixel(image, x, y, 32, 32, 32);
    ImageFloat ramp(1, y1 - y0 + 1);
    for (int y = y0; y <= y1; ++y) ramp.at(0, y - y0) = hi - (hi - lo) * float(y - y0) / float(y1 - y0);
    const ImageRGBA8 colours = colourise(ramp, lo, hi);
    for (int y = y0; y <= y1; ++y) {
        const std::uint8_t* c = colours.at(0, y - y0);
        for (int x = x0; x <= x1; ++x) setPixel(image, x, y, c[0], c[1], c[2]);
    }
    for (int x = x0 - 1; x <= x1 + 1; ++x) setPixel(image, x, y0 - 1, 255, 255, 255), setPixel(image, x, y1 + 1, 255, 255, 255);
    for (int y = y0 - 1; y <= y1 + 1; ++y) setPixel(image, x0 - 1, y, 255, 255, 255), setPixel(image, x1 + 1, y, 255, 255, 255);
    for (int i = 0; i < 5; ++i) {
        const int y = y0 + (y1 - y0) * i / 4;
        for (int x = x0 - 1 - kTick; x < x0 - 1; ++x) setPixel(image, x, y, 255, 255, 255);
    }
}

ImageRGBA8 renderLayer(const Project& project, const Scene& scene, const std::string& layerName,
                       const std::optional<std::string>& rangeText, const ViewTransform& view, int width, int height,
                       Context& context) {
    std::optional<std::pair<float, float>> range;
    if (rangeText) range = parseRange(*rangeText);
    services::LayerImage layer = services::renderLayerImage(project, scene, layerName, range, view, width, height, context);
    if (layer.stale)
        std::fprintf(stderr, "warning: the feature map is stale (its inputs changed since the bake); run foldvr bake "
                             "again to update it. Rendering it anyway.\n");
    drawLegend(layer.image, layer.lo, layer.hi);
    std::printf("legend: %g (bottom) .. %g (top)\n", double(layer.lo), double(layer.hi));
    return std::move(layer.image);
}

}  // namespace

// --top --folded: M drawn over the floor plan (left) beside M' inside P (right), both at the same scale.
ImageRGBA8 foldedPlan(const ImageRGBA8& floorPlan, const TopViewCamera& top, const NavMesh& navmesh, const Project& project) {
    const DerivedResults results(project);
    const std::string foldedPath = results.pathOf("folded_navmesh.obj");
    if (results.status(Stage::Fold) == ResultStatus::Missing)
        throw InputError(foldedPath, "no folding: run foldvr fold " + project.file + " first");
    if (results.status(Stage::Fold) == ResultStatus::Stale) std::fprintf(stderr, "warning: %s is stale (an input changed)\n", foldedPath.c_str());
    const RawPolygonMesh folded = readObj(foldedPath);
    if (folded.vertices.size() != navmesh.vertexCount()) throw InputError(foldedPath, "does not match the project's navigation mesh");
    const glm::dvec2 lo = top.centre - top.size * 0.5, hi = top.centre + top.size * 0.5;
    PlanCanvas left(floorPlan, lo, hi);
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        const auto q = navmesh.faceVertices(int(f));
        left.polygon({navmesh.vertex(q[0]), navmesh.vertex(q[1]), navmesh.vertex(q[2]), navmesh.vertex(q[3])}, {80, 200, 255, 255});
    }
    // The right panel: P and M' at the floor plan's scale, centred on P.
    const glm::dvec2 c = project.space.centre;
    glm::dvec2 flo = c - top.size * 0.5, fhi = c + top.size * 0.5;
    ImageRGBA8 dark(floorPlan.width, floorPlan.height);
    for (size_t i = 0; i < dark.pixels.size(); i += 4) dark.pixels[i] = dark.pixels[i + 1] = dark.pixels[i + 2] = 28, dark.pixels[i + 3] = 255;
    PlanCanvas right(dark, flo, fhi);
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        std::vector<glm::dvec2> quad;
        for (int v : folded.faces[f]) quad.emplace_back(folded.vertices[size_t(v)].x, folded.vertices[size_t(v)].z);
        right.polygon(quad, {80, 200, 255, 140});
    }
    const auto corners = project.space.corners();
    right.polygon({corners.begin(), corners.end()}, {255, 255, 255, 255}, 2);
    const ImageRGBA8 a = left.image(), b = right.image();
    ImageRGBA8 both(a.width + b.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        std::copy(a.at(0, y), a.at(0, y) + 4 * a.width, both.at(0, y));
        std::copy(b.at(0, y), b.at(0, y) + 4 * b.width, both.at(a.width, y));
    }
    return both;
}

int renderRedirected(const Arguments& args);  // cmd_render_redirected.cpp

int runRender(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "render", "PROJECT", {{"out", true}, {"depth", true}, {"size", true},
                        {"eye", true}, {"yaw", true}, {"pitch", true}, {"fov", true}, {"top", false},
                        {"verbose", false}, {"layer", true}, {"range", true}, {"folded", false},
                        {"redirected", false}, {"physical", true}, {"quad", true}, {"no-refinement", false}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    if (args.flag("redirected")) return renderRedirected(args);
    if (args.value("physical") || args.value("quad") || args.flag("no-refinement"))
        throw UsageError("--physical, --quad and --no-refinement need --redirected");
    const std::string out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(640, 480));
    if (args.flag("top") && (args.value("eye") || args.value("yaw") || args.value("pitch")))
        throw UsageError("--top cannot be combined with --eye, --yaw or --pitch");
    const std::optional<std::string> layer = args.value("layer");
    if (layer && *layer != "f" && *layer != "g") throw UsageError("--layer must be f or g, got " + *layer);
    if (args.value("range") && !layer) throw UsageError("--range needs --layer");
    if (args.flag("folded") && !args.flag("top")) throw UsageError("--folded needs --top");
    if (auto range = args.value("range")) parseRange(*range);

    const Project project = loadProject(args.positional()[0]);
    ConsoleContext context(args.flag("verbose"));
    const ProjectGeometry geometry = loadProjectGeometry(project, context);
    const Scene& scene = geometry.scene;
    const NavMesh& navmesh = geometry.navmesh;

    ViewTransform view;
    const TopViewCamera top = defaultTopView(navmesh, scene.statistics().bounds, double(width) / height);
    if (args.flag("top")) {
        view = top.transform();
    } else {
        PerspectiveCamera camera = defaultCamera(navmesh, project);
        if (auto eye = args.vector3("eye")) camera.eye = *eye;
        camera.yawDegrees = args.number("yaw").value_or(camera.yawDegrees);
        camera.pitchDegrees = args.number("pitch").value_or(camera.pitchDegrees);
        camera.fovYDegrees = args.number("fov").value_or(camera.fovYDegrees);
        if (camera.fovYDegrees <= 1 || camera.fovYDegrees >= 179) throw UsageError("--fov must be between 1 and 179 degrees");
        view = camera.transform(double(width) / height);
    }

    auto gl = createHeadlessContext();
    context.info("OpenGL: " + GlContext::describeCurrent());
    ImageRGBA8 image;
    if (layer) image = renderLayer(project, scene, *layer, args.value("range"), view, width, height, context);
    if (!layer || args.value("depth")) {
        const SceneGpu gpu(scene);
        const SceneRenderer renderer;
        const RenderedFrame frame = renderer.render(gpu, view, width, height);
        if (!layer) image = frame.colour;
        if (auto depth = args.value("depth")) writeDepthPng(*depth, frame.depth);
    }
    if (args.flag("folded")) image = foldedPlan(image, top, navmesh, project);
    writePng(out, image);
    std::printf("wrote %s (%dx%d)\n", out.c_str(), width, height);
    return 0;
}

}  // namespace foldvr::cli
