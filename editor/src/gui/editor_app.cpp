#include "gui/editor_app.h"

#include <epoxy/gl.h>
// epoxy must come before GLFW so GLFW does not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "foldvr/context.h"
#include "foldvr/errors.h"
#include "foldvr/gltf_loader.h"
#include "foldvr/image.h"
#include "foldvr/navmesh.h"
#include "foldvr/project.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_renderer.h"

namespace foldvr::gui {
namespace {

// Feeds the log panel.
class LogContext : public Context {
public:
    void log(LogLevel level, const std::string& message) override {
        lines.push_back((level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "") + message);
    }
    std::vector<std::string> lines;
};

struct OrbitCamera {
    glm::dvec3 target{0.0};
    double distance = 20.0, yawDegrees = 30.0, pitchDegrees = -35.0;

    PerspectiveCamera camera() const {
        PerspectiveCamera c;
        c.yawDegrees = yawDegrees;
        c.pitchDegrees = pitchDegrees;
        c.fovYDegrees = 60.0;
        c.eye = target - c.forward() * distance;
        return c;
    }
};

// The loaded project and what the viewport draws of it.
struct Document {
    Project project;
    Scene scene;
    std::optional<NavMesh> navmesh;
    std::unique_ptr<SceneGpu> gpu;
    SceneStatistics statistics;
};

std::unique_ptr<Document> openProject(const std::string& path, LogContext& log) {
    auto doc = std::make_unique<Document>();
    doc->project = loadProject(path);
    doc->scene = loadGltf(doc->project.scenePath(), log);
    doc->navmesh = NavMesh::load(doc->project.navmeshPath());
    doc->statistics = doc->scene.statistics();
    doc->gpu = std::make_unique<SceneGpu>(doc->scene);
    log.log(LogLevel::Info, "opened " + doc->project.file);
    return doc;
}

void handleCameraInput(OrbitCamera& orbit) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        orbit.yawDegrees -= io.MouseDelta.x * 0.3;
        orbit.pitchDegrees = std::clamp(orbit.pitchDegrees - io.MouseDelta.y * 0.3, -89.0, 89.0);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
        const PerspectiveCamera c = orbit.camera();
        const glm::dvec3 forward = c.forward();
        const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
        const glm::dvec3 up = glm::cross(right, forward);
        const double scale = orbit.distance * 0.002;
        orbit.target += (-right * double(io.MouseDelta.x) + up * double(io.MouseDelta.y)) * scale;
    }
    if (io.MouseWheel != 0.0f) orbit.distance = std::clamp(orbit.distance * std::pow(0.9, io.MouseWheel), 0.5, 5000.0);
}

void drawSidePanel(const Document* doc, const LogContext& log) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, 420), ImGuiCond_FirstUseEver);
    ImGui::Begin("Project");
    if (!doc) {
        ImGui::TextWrapped("No project. Open one with: foldvr PROJECT");
    } else {
        const SceneStatistics& s = doc->statistics;
        ImGui::Text("%s", std::filesystem::path(doc->project.file).filename().c_str());
        ImGui::Separator();
        ImGui::Text("Scene: %s", doc->project.scene.c_str());
        ImGui::Text("  %zu triangles, %zu materials", s.triangles, s.materials);
        ImGui::Text("  textured %.0f %%, area %.0f m^2", s.texturedFraction * 100.0, s.surfaceArea);
        if (doc->navmesh) {
            ImGui::Text("Navigation mesh: %s", doc->project.navmesh.c_str());
            ImGui::Text("  %zu quads, %.1f m^2 walkable", doc->navmesh->faceCount(), doc->navmesh->walkableArea());
        }
        ImGui::Text("Physical space: %.1f x %.1f m", doc->project.space.width, doc->project.space.depth);
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Log");
    ImGui::BeginChild("log", ImVec2(0, 0), true);
    for (const std::string& line : log.lines) ImGui::TextWrapped("%s", line.c_str());
    ImGui::EndChild();
    ImGui::End();
}

void saveWindow(const std::string& path, int width, int height) {
    ImageRGBA8 image(width, height);
    std::vector<std::uint8_t> rows(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int y = 0; y < height; ++y) std::memcpy(image.at(0, y), &rows[size_t(height - 1 - y) * width * 4], size_t(width) * 4);
    writePng(path, image);
}

}  // namespace

int runEditorApp(const EditorOptions& options) {
    if (!glfwInit()) throw Error("cannot open a window: GLFW failed to initialise (is DISPLAY set? run under Xvfb for headless use)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "FoldVR", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw Error("cannot open an OpenGL 4.5 core window");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int exitCode = 0;
    {
        GlContext::requireGl45();
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450");

        LogContext log;
        log.log(LogLevel::Info, "OpenGL: " + GlContext::describeCurrent());
        std::unique_ptr<Document> doc;
        OrbitCamera orbit;
        if (!options.projectPath.empty()) {
            try {
                doc = openProject(options.projectPath, log);
                glm::dvec2 lo, hi;
                doc->navmesh->bounds(lo, hi);
                const glm::dvec2 c = (lo + hi) * 0.5;
                orbit.target = glm::dvec3(c.x, doc->navmesh->floorHeight(), c.y);
                orbit.distance = std::max(hi.x - lo.x, hi.y - lo.y) * 1.2;
            } catch (const Error& e) {
                // The editor stays open and shows why the project did not open.
                log.log(LogLevel::Error, e.what());
            }
        }
        const std::string title = "FoldVR" + (doc ? " - " + std::filesystem::path(doc->project.file).filename().string() : std::string());
        glfwSetWindowTitle(window, title.c_str());
        const SceneRenderer renderer;

        for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
            glfwPollEvents();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            handleCameraInput(orbit);
            drawSidePanel(doc.get(), log);
            ImGui::Render();

            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            glViewport(0, 0, width, height);
            glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            if (doc && width > 0 && height > 0) renderer.draw(*doc->gpu, orbit.camera().transform(double(width) / height));
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (!options.screenshotPath.empty() && frame + 1 >= options.frames) {
                saveWindow(options.screenshotPath, width, height);
                break;
            }
            glfwSwapBuffers(window);
        }
        doc.reset();  // GL objects go while the context is still current
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}

}  // namespace foldvr::gui
