// ImGuiBackend over imgui_impl_glfw and imgui_impl_opengl3.
#include "ui/imgui_backend.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace penumbra::ui {

ImGuiBackend::ImGuiBackend(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is the app's, not a file in the cwd
  ImGui::StyleColorsDark();
  // Opaque panels: the view behind them never bleeds through, and window tests can find them
  // by their background colour.
  ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450");
}

ImGuiBackend::~ImGuiBackend() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiBackend::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiBackend::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiBackend::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiBackend::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace penumbra::ui
