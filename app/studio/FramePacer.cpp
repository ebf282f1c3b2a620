#include "app/studio/FramePacer.h"

#include <algorithm>
#include <chrono>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace momask::studio {
namespace {
double g_lastInput = 0.0;   // one window per process: GLFW's callbacks are plain functions
}

void FramePacer::noteInput() { g_lastInput = glfwGetTime(); }

FramePacer::FramePacer(GLFWwindow* window) {
    glfwSetCursorPosCallback(window, [](GLFWwindow*, double, double) { noteInput(); });
    glfwSetMouseButtonCallback(window, [](GLFWwindow*, int, int, int) { noteInput(); });
    glfwSetScrollCallback(window, [](GLFWwindow*, double, double) { noteInput(); });
    glfwSetKeyCallback(window, [](GLFWwindow*, int, int, int, int) { noteInput(); });
    glfwSetCharCallback(window, [](GLFWwindow*, unsigned int) { noteInput(); });
    glfwSetCursorEnterCallback(window, [](GLFWwindow*, int) { noteInput(); });
    glfwSetWindowFocusCallback(window, [](GLFWwindow*, int) { noteInput(); });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow*, int, int) { noteInput(); });
    glfwSetWindowRefreshCallback(window, [](GLFWwindow*) { noteInput(); });
    noteInput();   // the first second after start-up draws continuously
}

void FramePacer::waitForNextFrame(double frameStart, const FrameDemand& demand) const {
    const double due = frameStart + kFrameSeconds;
    const double now = glfwGetTime();
    if (demand.busy || now - g_lastInput < kAfterInputSeconds) {
        if (due > now) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
        glfwPollEvents();
        return;
    }
    glfwWaitEventsTimeout(demand.textInput ? kBlinkWakeSeconds : kIdleWakeSeconds);
}

}  // namespace momask::studio
