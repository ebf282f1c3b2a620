#pragma once
// When the next UI frame is drawn. A frame under Mesa's software renderer costs ~20 ms of a CPU
// core, so drawing 60 of them a second while nothing changes would take a third of a laptop's two
// cores from the model. The pacer draws continuously (capped at 60 Hz) while something moves — a
// motion plays, a job runs — and for a short while after every input event (hover highlights,
// tooltips after their delay, a click's effect); otherwise it sleeps in glfwWaitEventsTimeout until
// the next event, waking every kBlinkWakeSeconds while a text field has the keyboard (the cursor
// blinks) and every kIdleWakeSeconds otherwise (expiring notifications, the timeline's autosave).
// Times are glfwGetTime() seconds.
struct GLFWwindow;

namespace momask::studio {

struct FrameDemand {
    bool busy = false;        // something moves on screen: draw every frame
    bool textInput = false;   // a text field has the keyboard (ImGuiIO::WantTextInput)
};

class FramePacer {
public:
    static constexpr double kFrameSeconds = 1.0 / 60.0;   // the cap while drawing continuously
    static constexpr double kAfterInputSeconds = 1.0;     // continuous frames after the last input event
    static constexpr double kBlinkWakeSeconds = 0.5;
    static constexpr double kIdleWakeSeconds = 2.0;

    // Records input on `window` through GLFW's callbacks. Construct before
    // ImGui_ImplGlfw_InitForOpenGL(window, true), which chains to the callbacks it finds installed.
    explicit FramePacer(GLFWwindow* window);

    // Returns when the frame after the one that started at `frameStart` is due, with the events
    // that arrived processed: after the 60 Hz cap when `demand.busy` or input came within
    // kAfterInputSeconds, else at the next event or wake-up.
    void waitForNextFrame(double frameStart, const FrameDemand& demand) const;

    // What the input callbacks call (and main's drop callback, which it does not replace).
    static void noteInput();
};

}  // namespace momask::studio
