// GUI smoke test (docs/editor.md): scripted editor sessions driven by real X input events. Each test starts its own
// Xvfb server (ctest runs tests in parallel under one shared Xvfb, and a developer's DISPLAY must not get its pointer
// moved), opens the editor on a copy of the sample project with --frames 0, moves the pointer and presses keys with
// xdotool (XTEST events, as a user's), and quits with F12, which saves the screenshot. Every wait is bounded: each
// xdotool call runs under `timeout`, and the editor and Xvfb are killed when a test ends early.
//
// ImGui 1.86 polls the mouse position once per frame and keeps key state only, so the script moves first and presses
// later, and holds each pointer position, button and key for 0.3 s (several frames), longer when a try failed.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/image.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool onPath(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

void pause(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

// A child process, stopped (SIGTERM, then SIGKILL after 2 s) and reaped when the object goes unless it exited.
class Child {
public:
    Child() = default;
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    ~Child() { kill(); }

    // argv[0] is looked up on PATH. display: DISPLAY for the child (empty: unchanged). keepFd stays open in it.
    void start(const std::vector<std::string>& argv, const std::string& logPath, const std::string& display = "",
               int keepFd = -1) {
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        pid_ = fork();
        if (pid_ == 0) {
            prctl(PR_SET_PDEATHSIG, SIGKILL);  // gone with the test process, even if it crashes
            if (!display.empty()) setenv("DISPLAY", display.c_str(), 1);
            const int log = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (log >= 0) dup2(log, 1), dup2(log, 2);
            const int null = open("/dev/null", O_RDONLY);
            if (null >= 0) dup2(null, 0);
            for (int fd = 3; fd < 256; ++fd)
                if (fd != keepFd) close(fd);
            execvp(args[0], args.data());
            _exit(127);
        }
    }
    pid_t pid() const { return pid_; }
    bool running() const { return pid_ > 0; }

    // The exit status once the child exits within `seconds`; nothing (and the child still running) otherwise.
    std::optional<int> wait(double seconds) {
        const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
        while (pid_ > 0) {
            int status = 0;
            const pid_t r = waitpid(pid_, &status, WNOHANG);
            if (r == pid_) {
                pid_ = -1;
                return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            }
            if (r < 0 || Clock::now() > deadline) break;
            pause(0.05);
        }
        return std::nullopt;
    }

    void kill() {
        if (pid_ <= 0) return;
        ::kill(pid_, SIGTERM);  // lets Xvfb remove its lock file and socket
        if (wait(2.0)) return;
        ::kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }

private:
    pid_t pid_ = -1;
};

// A private Xvfb server; display() is empty when it did not start within 10 s.
class PrivateXvfb {
public:
    explicit PrivateXvfb(const fs::path& folder) {
        // One server starts at a time (ctest runs the sessions in parallel): servers starting together race for a
        // display number, a suspect in a CI run where an editor could not connect to its server mid-test.
        const int lock = open((fs::temp_directory_path() / "foldvr-xvfb.lock").c_str(), O_CREAT | O_RDWR, 0644);
        if (lock >= 0) flock(lock, LOCK_EX);
        struct Unlock {
            int fd;
            ~Unlock() {
                if (fd >= 0) close(fd);  // releases the lock
            }
        } unlock{lock};
        int fds[2];
        if (pipe(fds) != 0) return;
        server_.start({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"},
                      (folder / "xvfb.log").string(), "", fds[1]);
        close(fds[1]);
        std::string number;
        const auto deadline = Clock::now() + std::chrono::seconds(10);
        while (Clock::now() < deadline && number.find('\n') == std::string::npos) {
            pollfd p{fds[0], POLLIN, 0};
            if (poll(&p, 1, 100) <= 0) continue;
            char c[16];
            const ssize_t n = read(fds[0], c, sizeof c);
            if (n <= 0) break;
            number.append(c, size_t(n));
        }
        close(fds[0]);
        if (number.find('\n') != std::string::npos) display_ = ":" + number.substr(0, number.find('\n'));
        else server_.kill();
    }
    const std::string& display() const { return display_; }

private:
    Child server_;
    std::string display_;
};

// Output of a shell command (stderr dropped), bounded by `timeout`.
std::string capture(const std::string& command) {
    std::string out;
    FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
    if (!pipe) return out;
    char buffer[512];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    pclose(pipe);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

// One editor session on a private display.
class Session {
public:
    Session(const std::string& display, const fs::path& folder) : display_(display), folder_(folder) {}

    // How long each pointer position, button and key state is held: longer than a frame (see retry()).
    double settle = 0.3;

    // xdotool ARGS (at most 5 s), then a pause of `seconds` (default: settle) so that the editor draws its frames.
    bool xdo(const std::string& args, std::optional<double> seconds = {}) {
        const int rc = std::system(("DISPLAY=" + display_ + " timeout 5 xdotool " + args + " >/dev/null 2>&1").c_str());
        pause(seconds.value_or(settle));
        return rc == 0;
    }
    // The press and the release must each be seen by a frame with the pointer still in place: the pointer stays
    // put for two settles after each.
    bool click(int x, int y) { return xdo("mousemove " + xy(x, y)) && xdo("mousedown 1") && xdo("mouseup 1", 2 * settle); }
    bool drag(int x0, int y0, int x1, int y1) {
        return xdo("mousemove " + xy(x0, y0)) && xdo("mousedown 1", 2 * settle) &&
               xdo("mousemove " + xy((x0 + x1) / 2, (y0 + y1) / 2)) && xdo("mousemove " + xy(x1, y1)) &&
               xdo("mouseup 1", 2 * settle);
    }
    // Held for two settles: ImGui 1.86 misses a key that goes down and up between two frames (X autorepeat starts
    // after 0.66 s, and the editor's shortcuts ignore repeats).
    bool keys(const std::string& chord) { return xdo("keydown " + chord, 2 * settle) && xdo("keyup " + chord); }

    // Does `act` until the title shows its effect (`done`), holding every input longer on each try: a loaded machine
    // (ctest runs tests in parallel) can make frames slower than the first 0.3 s. False when three tries failed.
    bool retry(const std::function<bool()>& act, const std::function<bool(const std::string&)>& done) {
        for (double s : {0.3, 0.6, 1.2}) {
            settle = s;
            if (act() && waitForTitle(done, 3)) return true;
            std::printf("inputs held %.2f s were missed (title: %s)\n", s, title().c_str());
        }
        return false;
    }

    // The title of the editor's window ("" while it has none).
    std::string title() {
        if (window_.empty()) {
            const std::string found = capture("DISPLAY=" + display_ + " timeout 3 xdotool search --pid " +
                                              std::to_string(editor_.pid()));
            window_ = found.substr(0, found.find('\n'));
        }
        return window_.empty() ? "" : capture("DISPLAY=" + display_ + " timeout 3 xdotool getwindowname " + window_);
    }
    // Polls the title until `accept` takes it (true) or `seconds` pass (false).
    bool waitForTitle(const std::function<bool(const std::string&)>& accept, double seconds) {
        const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
        do {
            if (accept(title())) return true;
            pause(0.1);
        } while (Clock::now() < deadline);
        return false;
    }

    // Starts the editor with --frames 0 and waits until it drew its first frames (the title names the project).
    bool open(const std::string& project, const std::string& png, const std::vector<std::string>& extraArgs = {}) {
        // With the other sessions' servers starting beside it, GLFW now and then cannot connect to this one at the
        // first try (seen in CI runs): the editor then exits before drawing, and is started again, up to 3 times.
        for (int attempt = 0; attempt < 3; ++attempt) {
            if (attempt > 0) pause(1.0);
            if (openOnce(project, png, extraArgs)) return true;
            if (!exitStatus_ || foldvr::test::readFile(log()).find("GLFW failed to initialise") == std::string::npos) return false;
        }
        return false;
    }
    bool openOnce(const std::string& project, const std::string& png, const std::vector<std::string>& extraArgs) {
        std::vector<std::string> argv{FOLDVR_EXECUTABLE, "editor", project, "--size", "1280x800", "--frames", "0", "--screenshot", png};
        argv.insert(argv.end(), extraArgs.begin(), extraArgs.end());
        // The recent-projects list goes to the test's folder, not the user's configuration.
        setenv("XDG_CONFIG_HOME", (folder_ / "config").c_str(), 1);
        exitStatus_.reset();
        editor_.start(argv, log(), display_);
        const std::string name = fs::path(project).filename().string();
        const auto deadline = Clock::now() + std::chrono::seconds(30);
        while (Clock::now() < deadline) {
            if (title().find(name) != std::string::npos) {
                pause(1.0);  // the top view frames the mesh once its canvas size is known, a frame later
                return true;
            }
            if (const auto status = editor_.wait(0.0)) {  // it exited (or crashed) before drawing
                exitStatus_ = *status;
                return false;
            }
            pause(0.1);
        }
        return false;
    }
    // F12: the editor saves the screenshot and quits; its exit status, or nothing when it did not quit in 15 s.
    std::optional<int> finish() {
        xdo("key F12", 0.0);
        return editor_.wait(15);
    }
    // Kills the editor as a crash would: no chance to save or clean up.
    void crash() {
        if (editor_.running()) ::kill(editor_.pid(), SIGKILL);
        editor_.wait(5);
    }
    bool alive() { return editor_.running() && !editor_.wait(0.0); }
    std::string log() const { return (folder_ / "editor.log").string(); }
    // The editor's log, and how it ended when it exited before its window showed (128 + N: killed by signal N).
    std::string output() const {
        return foldvr::test::readFile(log()) + (exitStatus_ ? "\n(the editor exited with status " + std::to_string(*exitStatus_) + ")" : "");
    }

private:
    static std::string xy(int x, int y) { return std::to_string(x) + " " + std::to_string(y); }
    std::optional<int> exitStatus_;
    std::string display_;
    fs::path folder_;
    Child editor_;
    std::string window_;
};

bool dirtyTitle(const std::string& t) { return !t.empty() && t.back() == '*'; }
bool cleanTitle(const std::string& t) { return t.find("warehouse.foldvr") != std::string::npos && !dirtyTitle(t); }

// A copy of the sample project in the test's scratch folder; returns the project file.
fs::path copySample(const fs::path& folder) {
    const fs::path from = foldvr::test::sourcePath("projects/underworks_warehouse"), to = folder / "project";
    fs::create_directories(to);
    for (const char* file : {"warehouse.foldvr", "navmesh.obj", "scene.gltf", "scene.bin", "SOURCE.md"})
        fs::copy_file(from / file, to / file);
    fs::copy(from / "textures", to / "textures", fs::copy_options::recursive);
    return to / "warehouse.foldvr";
}

// Standard deviation of the luminance: a blank (single-colour) window gives 0.
double luminanceDeviation(const foldvr::ImageRGBA8& image) {
    double sum = 0, sum2 = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            const double l = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
            sum += l, sum2 += l * l;
        }
    const double n = double(image.width) * image.height, mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Pixels of the rectangle [x0, x1) x [y0, y1) that differ between the two images.
int differingPixels(const foldvr::ImageRGBA8& a, const foldvr::ImageRGBA8& b, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
            if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 24) ++n;
        }
    return n;
}

// Skips the test unless xdotool and Xvfb are installed; otherwise starts the private server.
#define START_PRIVATE_XVFB(folder, xvfb)                                                              \
    if (!onPath("xdotool") || !onPath("Xvfb") || !onPath("timeout"))                                   \
        GTEST_SKIP() << "needs xdotool, Xvfb and timeout (Debian: xdotool xvfb coreutils)";           \
    PrivateXvfb xvfb(folder);                                                                          \
    ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start: " << foldvr::test::readFile(folder / "xvfb.log")

// Where the sessions click, in the default tiled workspace of a 1280x800 window (docs/editor.md, "Workspace"; each
// session has its own configuration folder, so no saved splits move them).
constexpr int rectangleToolX = 853, toolbarY = 56;   // Top view toolbar (below the menu bar): Rectangle
constexpr int extrudeToolX = 945;                    // ... and Extrude
constexpr int pathToolX = 1160;                      // ... and Path
constexpr int leftBoundaryX = 775, leftBoundaryY = 500;  // the mesh's straight left edge, lower top view
constexpr int runButtonX = 357, runButtonY = 483;    // Folding, the dock's first tab: Run
constexpr int layerComboX = 788, layerComboY = 665;  // Layers, under the top view: the layer combo (f: 42 px below)
constexpr int onModelX = 720, onModelY = 711;        // ... and "on the model", once a layer is shown

}  // namespace

// Draw a rectangle outside the mesh, undo it, run the folding: nothing is saved, and the window shows the run.
TEST(EditorSession, DrawUndoAndFoldLeaveTheProjectUntouched) {
    const fs::path folder = foldvr::test::scratchDir();
    START_PRIVATE_XVFB(folder, xvfb);
    const fs::path project = copySample(folder);
    const fs::path navmesh = project.parent_path() / "navmesh.obj";
    const std::string projectBytes = foldvr::test::readFile(project), meshBytes = foldvr::test::readFile(navmesh);

    // The untouched start, for comparison.
    const std::string startPng = (folder / "start.png").string();
    {
        Child editor;
        editor.start({FOLDVR_EXECUTABLE, "editor", project.string(), "--size", "1280x800", "--frames", "5",
                      "--screenshot", startPng},
                     (folder / "start.log").string(), xvfb.display());
        ASSERT_EQ(editor.wait(30), std::optional<int>(0)) << foldvr::test::readFile(folder / "start.log");
    }
    const std::string png = (folder / "session.png").string();
    Session session(xvfb.display(), folder);
    ASSERT_TRUE(session.open(project.string(), png)) << "no editor window: " << session.output();
    ASSERT_TRUE(cleanTitle(session.title())) << session.title();

    // A rectangle outside the mesh, above the sloped wall on the left.
    EXPECT_TRUE(session.retry([&] { return session.click(rectangleToolX, toolbarY) && session.drag(730, 120, 770, 160); },
                              dirtyTitle))
        << "the rectangle was not drawn: " << session.title();
    EXPECT_TRUE(session.retry([&] { return session.keys("ctrl+z"); }, cleanTitle))
        << "Ctrl+Z did not undo: " << session.title();
    session.settle = 0.5;
    ASSERT_TRUE(session.click(runButtonX, runButtonY));
    pause(2.0);  // the solver steps on its worker thread; the window draws its state every frame
    ASSERT_EQ(session.finish(), std::optional<int>(0)) << "the editor did not quit on F12: " << session.output();

    const foldvr::ImageRGBA8 start = foldvr::readPng(startPng), shot = foldvr::readPng(png);
    ASSERT_EQ(shot.width, 1280);
    ASSERT_EQ(shot.height, 800);
    EXPECT_GT(luminanceDeviation(start), 20.0);
    EXPECT_GT(luminanceDeviation(shot), 20.0) << "the window looks blank";
    EXPECT_GT(differingPixels(start, shot, 0, 0, 1280, 800), 1000) << "the session left no trace on the window";
    // Undone: the top view where the rectangle was looks as at the start ...
    EXPECT_LT(differingPixels(start, shot, 716, 100, 800, 180), 84 * 80 / 50);
    // ... and Redo is enabled (it is greyed out at the start).
    EXPECT_GT(differingPixels(start, shot, 52, 169, 92, 187), 20);
    // The folding ran: its masses moved in the Folding window's canvas.
    EXPECT_GT(differingPixels(start, shot, 345, 590, 690, 765), 200) << "the folding did not run";

    // Nothing was saved.
    EXPECT_TRUE(foldvr::test::readFile(project) == projectBytes) << "the project file changed";
    EXPECT_TRUE(foldvr::test::readFile(navmesh) == meshBytes) << "navmesh.obj changed";
}

// One try of the second session on a fresh copy of the sample project in `folder`: "" when it worked, else what
// went wrong.
static std::string extrudeAndSave(const std::string& display, const fs::path& folder, double settle) {
    const fs::path project = copySample(folder);
    const fs::path navmesh = project.parent_path() / "navmesh.obj";
    const std::string meshBytes = foldvr::test::readFile(navmesh);
    const size_t quadsBefore = foldvr::NavMesh::load(navmesh.string()).faceCount();
    const std::string png = (folder / "session.png").string();
    Session session(display, folder);
    session.settle = settle;
    if (!session.open(project.string(), png)) return "no editor window: " + session.output();
    // The straight left boundary of the mesh runs down the lower half of the top view: drag one of its edges 20
    // pixels (about 1.5 m) to the left, onto the bare floor beside the wall.
    if (!session.click(extrudeToolX, toolbarY) || !session.drag(leftBoundaryX, leftBoundaryY, leftBoundaryX - 20, leftBoundaryY) ||
        !session.waitForTitle(dirtyTitle, 3))
        return "no quad was extruded: " + session.title();
    if (!session.keys("ctrl+s") || !session.waitForTitle(cleanTitle, 3)) return "Ctrl+S did not save: " + session.title();
    if (session.finish() != std::optional<int>(0)) return "the editor did not quit on F12: " + session.output();

    if (!(luminanceDeviation(foldvr::readPng(png)) > 20.0)) return "the window looks blank";
    if (foldvr::test::readFile(navmesh) == meshBytes) return "navmesh.obj was not saved";
    try {
        const size_t quads = foldvr::NavMesh::load(navmesh.string()).faceCount();
        // A missed click on the Extrude tool leaves the Select tool, whose drag moves vertices instead.
        if (quads != quadsBefore + 1)
            return "the saved mesh has " + std::to_string(quads) + " quads, not " + std::to_string(quadsBefore + 1);
        foldvr::loadProject(project.string());
    } catch (const std::exception& e) {
        return std::string("the saved project does not load: ") + e.what();
    }
    return "";
}

// A session whose missed inputs cannot be told from a wrong edit until its end, tried again on a fresh copy (in
// folder/tryN) with inputs held longer, up to three times: "" as soon as one try works, else the last failure.
static std::string triedThreeTimes(const std::string& display, const fs::path& folder,
                                   std::string (*once)(const std::string&, const fs::path&, double)) {
    std::string failure;
    int n = 0;
    for (double settle : {0.3, 0.6, 1.2}) {
        failure = once(display, folder / ("try" + std::to_string(++n)), settle);
        if (failure.empty()) break;
        std::printf("try %d (inputs held %.2f s): %s\n", n, settle, failure.c_str());
    }
    return failure;
}

// Extrude a boundary edge into a new quad and save with Ctrl+S: the saved mesh has one more quad and still loads.
// (An extruded quad rather than a drawn rectangle: it is connected to the mesh, so the saved mesh stays valid.)
// A try whose inputs were missed on a loaded machine cannot be told from a wrong edit until the end, so the whole
// session is tried again, on a fresh copy and with inputs held longer, up to three times.
TEST(EditorSession, AQuadSavedWithCtrlSReachesTheNavigationMesh) {
    const fs::path folder = foldvr::test::scratchDir();
    START_PRIVATE_XVFB(folder, xvfb);
    EXPECT_EQ(triedThreeTimes(xvfb.display(), folder, extrudeAndSave), "");
}

// One try of drawing a path with the Path tool from the mesh's left boundary onto the bare floor beside it and
// saving: "" when it worked, else what went wrong.
static std::string drawPathAndSave(const std::string& display, const fs::path& folder, double settle) {
    const fs::path project = copySample(folder);
    const fs::path navmesh = project.parent_path() / "navmesh.obj";
    const size_t quadsBefore = foldvr::NavMesh::load(navmesh.string()).faceCount();
    Session session(display, folder);
    session.settle = settle;
    if (!session.open(project.string(), (folder / "session.png").string())) return "no editor window: " + session.output();
    // Three nodes: on the boundary, 30 pixels (about 2.5 m) left of it, and 40 pixels up from there; Enter makes it.
    if (!session.click(pathToolX, toolbarY) || !session.click(leftBoundaryX, leftBoundaryY) ||
        !session.click(leftBoundaryX - 30, leftBoundaryY) || !session.click(leftBoundaryX - 30, leftBoundaryY - 40) ||
        !session.keys("Return") || !session.waitForTitle(dirtyTitle, 3))
        return "no path was drawn: " + session.title();
    if (!session.keys("ctrl+s") || !session.waitForTitle(cleanTitle, 3)) return "Ctrl+S did not save: " + session.title();
    if (session.finish() != std::optional<int>(0)) return "the editor did not quit on F12: " + session.output();
    try {
        // Loading validates it: the strip joined the mesh without overlapping it.
        const foldvr::NavMesh mesh = foldvr::NavMesh::load(navmesh.string());
        if (mesh.faceCount() < quadsBefore + 4)
            return "the saved mesh has " + std::to_string(mesh.faceCount()) + " quads, " + std::to_string(quadsBefore) + " before";
    } catch (const std::exception& e) {
        return std::string("the saved mesh does not load: ") + e.what();
    }
    return "";
}

// The Path tool: three clicks and Enter give a strip of quads joined to the mesh, saved with Ctrl+S (tried up to
// three times, on fresh copies and with inputs held longer, as the other drawing sessions).
TEST(EditorSession, APathDrawnWithThePathToolJoinsTheMeshAndIsSaved) {
    const fs::path folder = foldvr::test::scratchDir();
    START_PRIVATE_XVFB(folder, xvfb);
    EXPECT_EQ(triedThreeTimes(xvfb.display(), folder, drawPathAndSave), "");
}

// Autosave and recovery: an unsaved edit reaches the side file, never the project; after a crash the next session
// offers it back (Enter recovers it) and Ctrl+S saves it and removes the side file. Ctrl+Q with unsaved changes asks
// first: the window stays until the prompt is answered (Escape cancels).
TEST(EditorSession, UnsavedEditsSurviveACrashAndQuitAsksFirst) {
    const fs::path folder = foldvr::test::scratchDir();
    START_PRIVATE_XVFB(folder, xvfb);
    const fs::path project = copySample(folder);
    const fs::path navmesh = project.parent_path() / "navmesh.obj", autosave = project.string() + ".autosave";
    const std::string projectBytes = foldvr::test::readFile(project), meshBytes = foldvr::test::readFile(navmesh);
    const size_t quadsBefore = foldvr::NavMesh::load(navmesh.string()).faceCount();
    {
        Session session(xvfb.display(), folder / "crashed");
        fs::create_directories(folder / "crashed");
        ASSERT_TRUE(session.open(project.string(), (folder / "crashed.png").string(), {"--autosave", "1"})) << session.output();
        ASSERT_TRUE(session.retry([&] { return session.click(extrudeToolX, toolbarY) &&
                                                  session.drag(leftBoundaryX, leftBoundaryY, leftBoundaryX - 20, leftBoundaryY); },
                                  dirtyTitle))
            << "no quad was extruded: " << session.title();
        for (int i = 0; i < 100 && !fs::exists(autosave); ++i) pause(0.1);
        ASSERT_TRUE(fs::exists(autosave)) << "no autosave within 10 s: " << session.output();
        session.crash();
    }
    EXPECT_TRUE(foldvr::test::readFile(project) == projectBytes) << "the autosave touched the project file";
    EXPECT_TRUE(foldvr::test::readFile(navmesh) == meshBytes) << "the autosave touched navmesh.obj";

    fs::create_directories(folder / "recovered");
    Session session(xvfb.display(), folder / "recovered");
    // Once, in a CI run with the other sessions in parallel, the editor reopened right after the crash could not
    // connect to the server (GLFW failed to initialise); the reopening is tried three times, a second apart.
    bool reopened = false;
    for (int attempt = 0; attempt < 3 && !reopened; ++attempt) {
        if (attempt > 0) pause(1.0);
        reopened = session.open(project.string(), (folder / "recovered.png").string());
    }
    ASSERT_TRUE(reopened) << session.output();
    EXPECT_TRUE(session.retry([&] { return session.keys("Return"); }, dirtyTitle)) << "Enter did not recover: " << session.title();
    EXPECT_TRUE(session.retry([&] { return session.keys("ctrl+s"); }, cleanTitle)) << "Ctrl+S did not save: " << session.title();
    EXPECT_EQ(foldvr::NavMesh::load(navmesh.string()).faceCount(), quadsBefore + 1) << "the recovered quad was not saved";
    EXPECT_FALSE(fs::exists(autosave)) << "saving did not remove the autosave";

    EXPECT_TRUE(session.retry([&] { return session.keys("ctrl+z"); }, dirtyTitle)) << session.title();
    ASSERT_TRUE(session.keys("ctrl+q"));
    pause(1.0);
    EXPECT_TRUE(session.alive()) << "Ctrl+Q closed a project with unsaved changes without asking";
    EXPECT_TRUE(dirtyTitle(session.title())) << session.title();
    ASSERT_TRUE(session.keys("Escape"));
    pause(0.5);
    EXPECT_TRUE(session.alive()) << "Escape (Cancel) closed the editor";
    ASSERT_EQ(session.finish(), std::optional<int>(0)) << session.output();
    EXPECT_EQ(foldvr::NavMesh::load(navmesh.string()).faceCount(), quadsBefore + 1) << "the undo reached the file unsaved";
    const foldvr::ImageRGBA8 shot = foldvr::readPng((folder / "recovered.png").string());
    EXPECT_GT(luminanceDeviation(shot), 20.0);
}

// Switch layers: after a (coarse) bake, choosing f in the Layers window colours the top view's floor plan, and "on
// the model" shows it in the 3D viewport instead of the textured scene.
TEST(EditorSession, SwitchingToTheFeatureLayerColoursTheTopViewAndTheModel) {
    const fs::path folder = foldvr::test::scratchDir();
    START_PRIVATE_XVFB(folder, xvfb);
    const fs::path project = copySample(folder);
    foldvr::Project p = foldvr::loadProject(project.string());
    p.bake.viewpointSpacing = 4.0;  // a bake of seconds: the layer only has to exist
    p.bake.viewResolution = 64;
    foldvr::saveProject(p, project.string());
    const auto baked = foldvr::test::runFoldvr("bake " + project.string());
    ASSERT_EQ(baked.exitCode, 0) << baked.output;
    const std::string startPng = (folder / "start.png").string(), png = (folder / "layers.png").string();
    {
        Child editor;
        editor.start({FOLDVR_EXECUTABLE, "editor", project.string(), "--size", "1280x800", "--frames", "5", "--screenshot", startPng},
                     (folder / "start.log").string(), xvfb.display());
        ASSERT_EQ(editor.wait(30), std::optional<int>(0)) << foldvr::test::readFile(folder / "start.log");
    }
    Session session(xvfb.display(), folder);
    ASSERT_TRUE(session.open(project.string(), png)) << session.output();
    session.settle = 0.5;
    // The Layers window's combo, then its second item ("f: feature density"), then "on the model".
    ASSERT_TRUE(session.click(layerComboX, layerComboY));
    ASSERT_TRUE(session.click(layerComboX, layerComboY + 42));
    pause(1.0);
    ASSERT_TRUE(session.click(onModelX, onModelY));
    pause(1.0);
    ASSERT_EQ(session.finish(), std::optional<int>(0)) << session.output();
    const foldvr::ImageRGBA8 start = foldvr::readPng(startPng), shot = foldvr::readPng(png);
    const int topViewArea = (1270 - 716) * (610 - 100), viewportArea = (695 - 340) * (385 - 250);
    EXPECT_GT(differingPixels(start, shot, 716, 100, 1270, 610), topViewArea / 5) << "the top view shows no layer";
    EXPECT_GT(differingPixels(start, shot, 340, 250, 695, 385), viewportArea / 5) << "the model shows no layer";
    EXPECT_EQ(session.output().find("no feature map"), std::string::npos) << session.output();
}
