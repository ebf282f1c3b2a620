// momask-studio: the desktop app. Thin: parse flags, open the window, run the UI loop.
#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "render/Gl.h"   // before GLFW, which must not pull in the legacy GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/studio/FrameBenchmark.h"
#include "app/studio/FramePacer.h"
#include "app/studio/SoakRun.h"
#include "render/Framebuffer.h"
#include "ui/StudioApp.h"

namespace {

struct Options {
    std::string open;
    std::string screenshot;
    int frame = -1;
    std::string size = "1600x900";
    int quitAfterFrames = 0;
    std::string model;
    std::string prompt;
    float seconds = 0.0f;
    int seed = -1, steps = 0, variants = 0;
    int screenshotAtStep = 0;
    std::string character;
    float characterUnits = 100.0f;
    bool overlay = false;
    std::string project;
    std::string benchmark;
    double benchmarkSeconds = 10.0;
    int benchmarkRounds = 3;
    momask::studio::SoakOptions soak;
    std::string annotate;
    bool fineTuneWindow = false;
    std::string screenshotUi;
    std::string pointer;     // "X,Y" in window pixels; empty: the real mouse
    int clickFrame = 0;      // with pointer: the left button is down on this frame (1 = the first)
};

// Milliseconds since the process started (dynamic loading of libtorch included), from the kernel's
// start time of this process (10 ms resolution).
double msSinceProcessStart() {
    std::ifstream stat("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    std::istringstream fields(text.substr(text.rfind(')') + 2));   // after "pid (comm) "
    std::string field;
    for (int i = 3; i <= 22 && fields >> field; ++i) {}
    const double startSeconds = std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
    timespec now{};
    clock_gettime(CLOCK_BOOTTIME, &now);
    return (static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - startSeconds) * 1000.0;
}

// When a scripted screenshot (--screenshot) may be taken: after a few frames (ImGui measures its
// windows first), and with --prompt only once the generation has finished (or, with
// --screenshot-at-step K, once the progress panel shows step K).
class ScreenshotScript {
public:
    explicit ScreenshotScript(const Options& o) : o_(o) {}

    // Called after each frame; true on the frame to capture.
    bool due(momask::ui::StudioApp& app) {
        ++frames_;
        if (o_.screenshot.empty()) return false;
        if (!o_.prompt.empty()) {
            if (o_.screenshotAtStep > 0) return app.decodingProgress().stepsSeen() >= o_.screenshotAtStep;
            const momask::generate::JobState state = app.generationState();
            if (state == momask::generate::JobState::Loading || state == momask::generate::JobState::Running) return false;
            if (!generated_) {
                generated_ = true;
                settledAt_ = frames_;
                app.playback().setPlaying(false);
                if (o_.frame >= 0) app.playback().seek(static_cast<float>(o_.frame) / app.playback().fps());
            }
        }
        return settle();
    }
    bool failed(const momask::ui::StudioApp& app) const {
        return !o_.prompt.empty() && o_.screenshotAtStep == 0 && app.generationState() != momask::generate::JobState::Finished;
    }

private:
    bool settle() {
        if (settledAt_ < 0) settledAt_ = frames_;
        return frames_ - settledAt_ == kSettleFrames;
    }
    static constexpr int kSettleFrames = 3;
    const Options& o_;
    int frames_ = 0, settledAt_ = -1;
    bool generated_ = false;
};

std::vector<std::string> g_dropped;   // paths dropped on the window, consumed by the loop


void writeScreenshot(const std::string& path, GLFWwindow* window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    std::vector<uint8_t> bottomUp(static_cast<size_t>(w) * h * 4), topDown(bottomUp.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    const size_t row = static_cast<size_t>(w) * 4;
    for (int y = 0; y < h; ++y) std::copy_n(&bottomUp[(h - 1 - y) * row], row, &topDown[y * row]);
    for (size_t i = 3; i < topDown.size(); i += 4) topDown[i] = 255;
    momask::render::writePng(path, w, h, topDown);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"MoMask Studio: text to 3D character animation"};
    Options opt;
    cli.add_option("--open", opt.open, "BVH file to open")->check(CLI::ExistingFile);
    cli.add_option("--screenshot", opt.screenshot, "render, write this PNG and exit");
    cli.add_option("--frame", opt.frame, "frame to show (with --screenshot)");
    cli.add_option("--size", opt.size, "window size WxH in pixels");
    cli.add_option("--quit-after-frames", opt.quitAfterFrames, "exit after this many frames (for tests)");
    cli.add_option("--model", opt.model, "model directory (default: the shipped one)");
    cli.add_option("--prompt", opt.prompt, "generate this text at start (as the Generate button does)");
    cli.add_option("--seconds", opt.seconds, "duration of the generated motion")->check(CLI::PositiveNumber);
    cli.add_option("--seed", opt.seed, "random seed of the generation")->check(CLI::NonNegativeNumber);
    cli.add_option("--steps", opt.steps, "decoding steps")->check(CLI::PositiveNumber);
    cli.add_option("--variants", opt.variants, "motions generated together")->check(CLI::Range(1, 8));
    cli.add_option("--project", opt.project, "a .momask project to open (its timeline plays)")->check(CLI::ExistingFile);
    cli.add_option("--character", opt.character, "a skinned .glb/.gltf character to drive instead of the default")
        ->check(CLI::ExistingFile);
    cli.add_option("--character-units", opt.characterUnits, "centimetres per unit of --character (glTF: metres = 100)")
        ->check(CLI::PositiveNumber);
    cli.add_option("--benchmark", opt.benchmark, "measure frame times idle and while generating, write this JSON and exit");
    cli.add_option("--benchmark-seconds", opt.benchmarkSeconds, "clip length generated by --benchmark")->check(CLI::PositiveNumber);
    cli.add_option("--benchmark-rounds", opt.benchmarkRounds, "generations measured by --benchmark")->check(CLI::PositiveNumber);
    cli.add_option("--soak", opt.soak.output,
                   "scripted soak: many generations with random cancels, write this JSON and exit (docs/SOAK.md)");
    cli.add_option("--soak-rounds", opt.soak.rounds, "generations (and inpaints) of --soak")->check(CLI::PositiveNumber);
    cli.add_option("--soak-seed", opt.soak.seed, "random seed of --soak's script");
    cli.add_option("--soak-cancels", opt.soak.cancels, "rounds of --soak that are cancelled (default: 1 in 5)")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--soak-max-seconds", opt.soak.maxSeconds, "longest clip --soak generates (from 2 s)")->check(CLI::Range(2.0, 60.0));
    cli.add_option("--soak-finetune-data", opt.soak.fineTuneData, "takes for --soak's fine-tune cancels (none: skipped)")
        ->check(CLI::ExistingDirectory);
    cli.add_option("--soak-finetune-cancels", opt.soak.fineTuneCancels, "fine-tunes --soak starts and cancels")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--soak-finetune-max-delay", opt.soak.fineTuneMaxDelay, "longest wait (s) from a fine-tune's Start to its Cancel")
        ->check(CLI::NonNegativeNumber);
    cli.add_flag("--soak-model-loss", opt.soak.modelLoss,
                 "after --soak's rounds: delete and truncate a copy of the model while the app uses it");
    cli.add_option("--annotate", opt.annotate, "open the annotation window on this folder of takes (its first take plays)")
        ->check(CLI::ExistingDirectory);
    cli.add_flag("--finetune-window", opt.fineTuneWindow, "open the fine-tune window");
    cli.add_option("--screenshot-ui", opt.screenshotUi, "open a Help window, or File > Open's file browser, at start (for screenshots)")
        ->check(CLI::IsMember({"shortcuts", "example-prompts", "about", "file-browser"}));
    cli.add_option("--pointer", opt.pointer, "hold the mouse pointer at X,Y (window pixels) in every frame, e.g. for a tooltip");
    cli.add_option("--click-frame", opt.clickFrame, "with --pointer: press the left button on this frame, e.g. to open a menu")
        ->check(CLI::PositiveNumber);
    cli.add_flag("--overlay", opt.overlay, "draw the stick figure over the character instead of beside it");
    cli.add_option("--screenshot-at-step", opt.screenshotAtStep, "with --prompt: capture once decoding reaches this step")
        ->check(CLI::PositiveNumber);
    CLI11_PARSE(cli, argc, argv);

    float pointerX = 0.0f, pointerY = 0.0f;
    if (!opt.pointer.empty() && std::sscanf(opt.pointer.c_str(), "%f,%f", &pointerX, &pointerY) != 2) {
        std::fprintf(stderr, "momask-studio: error: --pointer must be X,Y, got '%s'\n", opt.pointer.c_str());
        return 1;
    }
    int width = 1600, height = 900;
    if (std::sscanf(opt.size.c_str(), "%dx%d", &width, &height) != 2 || width < 320 || height < 240) {
        std::fprintf(stderr, "momask-studio: error: --size must be WxH with W >= 320 and H >= 240, got '%s'\n", opt.size.c_str());
        return 1;
    }

    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "momask-studio: GLFW error %d: %s\n", code, text); });
    if (!glfwInit()) {
        std::fprintf(stderr, "momask-studio: error: could not initialise GLFW (is a display available? try xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(width, height, "MoMask Studio", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "momask-studio: error: could not create an OpenGL 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    const bool scripted = !opt.screenshot.empty() || !opt.benchmark.empty() || !opt.soak.output.empty();
    glfwSwapInterval(scripted ? 0 : 1);
    glfwSetDropCallback(window, [](GLFWwindow*, int count, const char** paths) {
        for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
        momask::studio::FramePacer::noteInput();
    });
    const momask::studio::FramePacer pacer(window);   // before ImGui's GLFW backend, which chains to its callbacks

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;   // the panels are laid out by StudioApp, which remembers their sizes itself
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window, &xscale, &yscale);
    const float dpi = std::max(1.0f, xscale);
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (std::filesystem::exists(font)) io.Fonts->AddFontFromFileTTF(font, 15.0f * dpi);
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(dpi);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int rc = 0;
    {
        // Scripted screenshots, benchmarks and soaks neither read nor write the remembered layout: they stay reproducible.
        const std::filesystem::path settings = scripted ? std::filesystem::path() : momask::ui::settingsDirectory() / "settings.json";
        momask::ui::StudioApp app(momask::ui::StudioOptions{opt.model, 0, settings});
        if (!opt.character.empty() && !app.viewport().loadCharacter(opt.character, opt.characterUnits) && !opt.screenshot.empty()) rc = 1;
        if (!opt.open.empty() && !app.openBvh(opt.open) && !opt.screenshot.empty()) rc = 1;
        if (!opt.project.empty() && !app.openProject(opt.project) && !opt.screenshot.empty()) rc = 1;
        if (!opt.annotate.empty()) {
            app.showAnnotation(true);
            if (!app.annotation().open(opt.annotate) && !opt.screenshot.empty()) rc = 1;
            if (app.annotation().set() && app.annotation().set()->size() > 0) app.showAnnotatedTake(0);
        }
        app.showFineTune(opt.fineTuneWindow);
        app.showShortcuts(opt.screenshotUi == "shortcuts");
        app.showExamplePrompts(opt.screenshotUi == "example-prompts");
        app.showAbout(opt.screenshotUi == "about");
        if (opt.screenshotUi == "file-browser") app.fileMenu().run(momask::ui::FileMenu::Command::Open);
        // The window's close button is File > Quit: it asks about unsaved changes first.
        glfwSetWindowUserPointer(window, &app);
        glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
            glfwSetWindowShouldClose(w, GLFW_FALSE);
            static_cast<momask::ui::StudioApp*>(glfwGetWindowUserPointer(w))->fileMenu().run(momask::ui::FileMenu::Command::Quit);
        });
        app.fileMenu().chooser().setWake([] { glfwPostEmptyEvent(); });   // a native dialog answered: draw now
        std::string title;
        if (opt.frame >= 0) {
            app.playback().setPlaying(false);
            app.playback().seek(static_cast<float>(opt.frame) / app.playback().fps());
        }
        if (!opt.screenshot.empty()) app.playback().setPlaying(false);
        if (!opt.prompt.empty()) {
            momask::ui::PromptSettings& s = app.promptSettings();
            s.prompt = opt.prompt;
            if (opt.seconds > 0) s.seconds = opt.seconds;
            if (opt.seed >= 0) s.seed = opt.seed;
            if (opt.steps > 0) s.steps = opt.steps;
            if (opt.variants > 0) s.variants = opt.variants;
            app.startGeneration();
        }
        if (opt.overlay) app.viewport().options().sideBySide = false;
        ScreenshotScript script(opt);
        std::optional<momask::studio::FrameBenchmark> benchmark;
        if (!opt.benchmark.empty()) benchmark.emplace(opt.benchmark, opt.benchmarkSeconds, opt.benchmarkRounds);
        std::optional<momask::studio::SoakRun> soak;
        if (!opt.soak.output.empty()) soak.emplace(opt.soak);

        auto last = std::chrono::steady_clock::now();
        const auto start = last;
        int frames = 0;
        glfwPollEvents();
        while (!glfwWindowShouldClose(window)) {
            const auto frameStart = std::chrono::steady_clock::now();
            const double frameStartSeconds = glfwGetTime();
            for (const std::string& path : g_dropped) app.fileMenu().open(path);
            g_dropped.clear();
            const auto now = std::chrono::steady_clock::now();
            const float dt = std::chrono::duration<float>(now - last).count();
            last = now;

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            if (!opt.pointer.empty()) {   // after the backend, which reads the real mouse
                io.MousePos = ImVec2(pointerX, pointerY);
                io.MouseDown[0] = frames + 1 == opt.clickFrame;
            }
            ImGui::NewFrame();
            app.frame(dt, std::chrono::duration<double>(now - start).count());
            if (app.fileMenu().quitConfirmed()) glfwSetWindowShouldClose(window, GLFW_TRUE);
            if (app.fileMenu().windowTitle() != title) {
                title = app.fileMenu().windowTitle();
                glfwSetWindowTitle(window, title.c_str());
            }
            ImGui::Render();
            int fbw = 0, fbh = 0;
            glfwGetFramebufferSize(window, &fbw, &fbh);
            glViewport(0, 0, fbw, fbh);
            glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            ++frames;
            if (script.due(app)) {
                try {
                    writeScreenshot(opt.screenshot, window);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "momask-studio: error: %s\n", e.what());
                    rc = 1;
                }
                if (script.failed(app)) {
                    std::fprintf(stderr, "momask-studio: error: generation %s: %s\n",
                                 momask::generate::jobStateName(app.generationState()), app.generation().error().c_str());
                    rc = 1;
                }
                glfwSetWindowShouldClose(window, GLFW_TRUE);
            }
            if (opt.quitAfterFrames > 0 && frames >= opt.quitAfterFrames) glfwSetWindowShouldClose(window, GLFW_TRUE);
            glfwSwapBuffers(window);
            if (benchmark) {
                glFinish();   // the frame is on screen: measure all of its work
                const auto end = std::chrono::steady_clock::now();
                const double ms = frames == 1 ? msSinceProcessStart() : std::chrono::duration<double, std::milli>(end - frameStart).count();
                if (!benchmark->afterFrame(app, ms)) glfwSetWindowShouldClose(window, GLFW_TRUE);
            }
            if (soak && !soak->afterFrame(app)) {
                glfwSetWindowShouldClose(window, GLFW_TRUE);
                rc = std::max(rc, soak->exitCode());
            }
            // Scripts draw every frame (paced like a 60 Hz display), but the benchmark's still phase,
            // which measures what the app costs while nothing moves.
            const bool drawEveryFrame = (benchmark && !benchmark->still()) || soak || !opt.screenshot.empty() || opt.quitAfterFrames > 0;
            pacer.waitForNextFrame(frameStartSeconds, {app.animating() || drawEveryFrame, ImGui::GetIO().WantTextInput});
        }
        app.saveSettings();
        glfwSetWindowCloseCallback(window, nullptr);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return rc;
}
