// foldvr bake PROJECT: Step 1, the visual feature map, with progress, Ctrl-C and per-view dumps.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/project/project_geometry.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/headless_view_source.h"
#include "foldvr/render/layer_renderer.h"
#include "foldvr/render/scene_view_source.h"
#include "foldvr/runtime/errors.h"
#include "services/view_layers.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr bake PROJECT [--force] [--dump-views DIR [--views I,J,...]] [--verbose]\n"
    "  Bakes the visual feature map (f and g on the scene's atlas) into PROJECT.d/feature_map.bin. Skips the work\n"
    "  when the stored map is up to date, unless --force. Ctrl-C stops it and leaves the previous map as it was.\n"
    "  Keeps the layer terms beside it (feature_terms.bin): after a change of the weights w1-w6 or of the blur only\n"
    "  f is combined again (no viewpoint rendered), and after a mesh edit that only added viewpoints only those are\n"
    "  baked. A new scene or layer setting (Canny, Hough, corners, occlusion, view or atlas resolution), or\n"
    "  --force, bakes every viewpoint.\n"
    "  --dump-views writes the per-view layers (colour, depth, detail, salience, edges, lines, corners, combined)\n"
    "  of the viewpoints given by --views (indices; default: the first and the middle one) as PNGs into DIR.\n";

std::vector<size_t> parseIndices(const std::string& text, size_t count) {
    std::vector<size_t> out;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
        char* end = nullptr;
        const long v = std::strtol(part.c_str(), &end, 10);
        if (part.empty() || *end != '\0' || v < 0 || size_t(v) >= count)
            throw UsageError("--views: '" + part + "' is not a viewpoint index (0 to " + std::to_string(count - 1) + ")");
        out.push_back(size_t(v));
    }
    return out;
}

// Per-view layers as the paper's Fig. 2 (view_layers.h), as DIR/view<I>_<face>_<layer>.png.
void dumpViews(FeatureBaker& baker, ViewSource& source, const Scene& scene, const BakeParameters& parameters,
               const std::vector<size_t>& indices, const std::string& dir) {
    std::filesystem::create_directories(dir);
    for (size_t index : indices) {
        if (InterruptGuard::interrupted()) throw Cancelled();
        const auto faces = services::viewLayerImages(baker, source, scene, parameters, index);
        for (int f = 0; f < 6; ++f)
            for (const services::NamedImage& layer : faces[size_t(f)])
                writePng(dir + "/view" + std::to_string(index) + "_" + services::kCubeFaceNames[f] + "_" + layer.name + ".png", layer.image);
        std::printf("wrote the layers of viewpoint %zu to %s/\n", index, dir.c_str());
    }
}

}  // namespace

int runBake(int argc, char** argv) {
    const std::optional<Arguments> parsed =
        parseSubcommand(argc, argv, "bake", "PROJECT", {{"force", false}, {"dump-views", true}, {"views", true},
                        {"verbose", false}}, kHelp);
    if (!parsed) return 0;
    const Arguments& args = *parsed;
    // From here on Ctrl-C only sets a flag that the viewpoint loop checks: nothing half-written, whenever it comes.
    InterruptGuard interrupt;
    const Project project = loadProject(args.positional()[0]);
    const DerivedResults results(project);
    const std::string mapPath = results.pathOf("feature_map.bin");
    const bool dumping = args.value("dump-views").has_value();
    if (!dumping && !args.flag("force") && results.status(Stage::Bake) == ResultStatus::Fresh) {
        std::printf("feature map %s is up to date (use --force to bake again)\n", mapPath.c_str());
        return 0;
    }

    if (dumping) {
        ConsoleContext context(args.flag("verbose"));
        const ProjectGeometry geometry = loadProjectGeometry(project, context);
        const Scene& scene = geometry.scene;
        const NavMesh& navmesh = geometry.navmesh;
        auto gl = createHeadlessContext();
        const SceneGpu gpu(scene);
        const SceneRenderer renderer;
        SceneViewSource source(gpu, renderer);
        FeatureBaker baker(scene, navmesh, project.bake, context);
        const size_t n = baker.viewpoints().size();
        const std::vector<size_t> indices = args.value("views") ? parseIndices(*args.value("views"), n) : std::vector<size_t>{0, n / 2};
        dumpViews(baker, source, scene, project.bake, indices, *args.value("dump-views"));
        return 0;
    }
    StageConsole context(args.flag("verbose"));  // a progress bar per viewpoint; Ctrl-C becomes a cancel the bake polls
    const BakeStageResult result = bakeProject(project, headlessBake(args.flag("force")), context);
    context.done();
    const BakeTimings& t = result.timings;
    std::printf("wrote %s: %s in %.1f s (atlas %.2f s, detail %.2f s, render %.2f s, salience %.2f s, "
                "edges/lines/corners %.2f s, projection %.2f s, combination and blur %.2f s)\n",
                result.mapPath.c_str(), describeBake(result).c_str(), result.seconds, t.atlas, t.detail, t.render, t.salience,
                t.edgesLinesCorners, t.projection, t.blur);
    std::printf("kept the layer terms for weight changes: %s (%.1f MB in memory)\n", result.termsPath.c_str(),
                double(result.termsMemoryBytes) / 1e6);
    return 0;
}

}  // namespace foldvr::cli
