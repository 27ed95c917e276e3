// foldvr render PROJECT: one conventional frame (perspective or top view) with optional linear depth.
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "foldvr/context.h"
#include "foldvr/errors.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/view_defaults.h"

namespace foldvr::cli {
namespace {

const char* kHelp =
    "usage: foldvr render PROJECT --out F.png [--size WxH] [--depth D.png]\n"
    "                     [--eye x,y,z] [--yaw DEG] [--pitch DEG] [--fov DEG] | [--top]\n"
    "  Renders the scene from a virtual camera (default: the first quad's centre at eye height, yaw 0 = looking\n"
    "  along -Z) or, with --top, an orthographic top view of the navigation mesh's area (+x right, +z down).\n"
    "  --depth writes linear depth as a 16-bit PNG in millimetres (0 = nothing drawn).\n"
    "  --size defaults to 640x480.\n";

}  // namespace

int runRender(int argc, char** argv) {
    Arguments args(argc, argv, 1,
                   {{"help", false}, {"out", true}, {"depth", true}, {"size", true}, {"eye", true}, {"yaw", true},
                    {"pitch", true}, {"fov", true}, {"top", false}, {"verbose", false}});
    if (args.flag("help")) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("render needs exactly one PROJECT");
    const std::string out = args.required("out");
    const auto [width, height] = args.size("size").value_or(std::make_pair(640, 480));
    if (args.flag("top") && (args.value("eye") || args.value("yaw") || args.value("pitch")))
        throw UsageError("--top cannot be combined with --eye, --yaw or --pitch");

    const Project project = loadProject(args.positional()[0]);
    ConsoleContext context(args.flag("verbose"));
    const Scene scene = loadGltf(project.scenePath(), context);
    const NavMesh navmesh = NavMesh::load(project.navmeshPath());

    ViewTransform view;
    if (args.flag("top")) {
        view = defaultTopView(navmesh, scene.statistics().bounds, double(width) / height).transform();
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
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    const RenderedFrame frame = renderer.render(gpu, view, width, height);
    writePng(out, frame.colour);
    if (auto depth = args.value("depth")) writeDepthPng(*depth, frame.depth);
    std::printf("wrote %s (%dx%d)\n", out.c_str(), width, height);
    return 0;
}

}  // namespace foldvr::cli
