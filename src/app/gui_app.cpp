#include "app/gui_app.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "app/builtin_dataset.h"
#include "app/exit_codes.h"
#include "app/gui_settings.h"
#include "app/manifest_toml.h"
#include "app/model_view.h"
#include "app/panels.h"
#include "app/scene_view.h"
#include "core/data_root.h"
#include "render/context.h"
#include "render/png.h"
#include "render/renderer.h"

#ifndef MODEMORPH_SOURCE_DIR
#define MODEMORPH_SOURCE_DIR "."
#endif

namespace mm::app {
namespace {

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

// Ctrl-C / SIGTERM end the loop normally, so the settings are saved (the one process-wide flag a signal needs).
volatile std::sig_atomic_t gStopRequested = 0;
void onStopSignal(int) { gStopRequested = 1; }

void onDrop(GLFWwindow* window, int count, const char** paths) {
  auto* state = static_cast<AppState*>(glfwGetWindowUserPointer(window));
  if (!state) return;
  for (int i = 0; i < count; ++i) state->dropQueue.emplace_back(paths[i]);
}

}  // namespace

std::filesystem::path defaultManifest() {
  const std::filesystem::path manifest =
      std::filesystem::path(MODEMORPH_SOURCE_DIR) / "assets" / "datasets" / "hdm05-reach.toml";
  std::error_code ec;
  if (!std::filesystem::exists(manifest, ec)) return {};
  auto parsed = readManifest(manifest, defaultDataRoot());
  if (!parsed || parsed->cells.empty()) return {};
  if (!std::filesystem::exists(parsed->resolve(parsed->cells.front().motion), ec)) return {};
  return manifest;
}

std::filesystem::path settingsFile() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::filesystem::path(x) / "modemorph" / "imgui.ini";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".config" / "modemorph" / "imgui.ini";
  return {};
}

Result<std::unique_ptr<GuiSession>> GuiSession::create(const GuiOptions& options) {
  std::unique_ptr<GuiSession> s(new GuiSession());
  if (Status st = s->init(options); !st) return st.error();
  return s;
}

bool GuiSession::offscreen() const { return context_->backend() == render::Backend::kOffscreen; }

Status GuiSession::init(const GuiOptions& options) {
  options_ = options;
  const bool headless = options.frames > 0;
  const bool useOffscreen = options.offscreen || (headless && !haveDisplay());
  render::ContextOptions co;
  co.backend = useOffscreen ? render::Backend::kOffscreen : render::Backend::kWindow;
  co.width = options.width;
  co.height = options.height;
  co.vsync = !headless;
  co.samples = 1;  // ImGui needs no multisampling; the 3D view has its own 4x target (view_target.h)
  co.title = "modemorph";
  auto ctx = render::createContext(co);
  if (!ctx) return ctx.error();
  context_ = std::move(ctx.value());
  auto renderer = render::Renderer::create();
  if (!renderer) return renderer.error();
  renderer_ = std::move(renderer.value());
  view_ = std::make_unique<ViewTarget>();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imguiReady_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  if (!headless && options.persistSettings) {
    const std::filesystem::path ini = settingsFile();
    std::error_code ec;
    if (!ini.empty()) std::filesystem::create_directories(ini.parent_path(), ec);
    if (!ini.empty() && !ec) {
      iniPath_ = ini.string();
      io.IniFilename = iniPath_.c_str();  // loaded by the first NewFrame, saved on exit
    }
  }
  registerSettingsHandler(state_);
  static constexpr std::pair<const char*, AppState::Tab> kTabs[] = {
      {"morph", AppState::Tab::kMorph}, {"truncation", AppState::Tab::kTruncation}, {"dtw", AppState::Tab::kDtw},
      {"plots", AppState::Tab::kPlots}, {"files", AppState::Tab::kFiles}};
  for (const auto& [name, tab] : kTabs) {
    if (options.tab == name) state_.requestedTab = tab;
  }
  if (!options.tab.empty() && !state_.requestedTab) return makeError("--tab: expected morph, truncation, dtw, plots or files, got '" + options.tab + "'");
  state_.pendingScripts = headless ? std::vector<std::string>{} : options.sets;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;
  if (!useOffscreen) {
    GLFWwindow* window = context_->window();
    glfwSetWindowUserPointer(window, &state_);
    glfwSetDropCallback(window, onDrop);
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) return makeError("ImGui GLFW back end failed to start");
    platformReady_ = true;
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(context_->width()), static_cast<float>(context_->height()));
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) return makeError("ImGui OpenGL3 back end failed to start");
  rendererReady_ = true;
  return okStatus();
}

GuiSession::~GuiSession() {
  state_.job.cancel();
  state_.dtwJob.cancel();
  state_.job.wait();
  state_.dtwJob.wait();
  if (context_) (void)context_->makeCurrent();
  if (rendererReady_) ImGui_ImplOpenGL3_Shutdown();
  if (platformReady_) ImGui_ImplGlfw_Shutdown();
  for (unsigned* t : {&state_.dtw.texture, &state_.plots.texture}) {
    if (*t) {
      GLuint id = *t;
      glDeleteTextures(1, &id);
    }
  }
  if (imguiReady_) {
    if (ImGui::GetIO().IniFilename) ImGui::SaveIniSettingsToDisk(ImGui::GetIO().IniFilename);
    ImGui::DestroyContext();
  }
  view_.reset();
  renderer_.reset();
  context_.reset();
}

void GuiSession::startBuild() {
  std::filesystem::path manifest = options_.manifest;
  if (manifest.empty() && !options_.builtin) manifest = defaultManifest();
  if (!manifest.empty()) {
    openManifest(state_, manifest);
    return;
  }
  state_.info("no motion data found: showing the built-in walking data set (" + builtinDatasetDir().string() + ")");
  state_.job.start("builtin-walk", [](const ProgressFn& progress, const CancelToken* cancel) -> Result<MorphModel> {
    if (progress) progress(0.0, "generating the built-in walks");
    auto m = writeBuiltinDataset(builtinDatasetDir());
    if (!m) return m.error();
    return buildMorphModel(*m, progress, cancel);
  });
}

Status GuiSession::waitForModel() {
  state_.job.wait();
  pollModelJob(state_);
  if (!state_.view.model()) {
    for (auto it = state_.messages.rbegin(); it != state_.messages.rend(); ++it) {
      if (it->error) return makeError(it->text);
    }
    return makeError("no model was built");
  }
  return okStatus();
}

bool GuiSession::shouldClose() const { return context_->shouldClose(); }

void GuiSession::cameraInput() {
  ImGuiIO& io = ImGui::GetIO();
  const ViewOptions& o = state_.options;
  const float top = io.DisplaySize.y - static_cast<float>(o.viewportY + o.viewportH);
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= static_cast<float>(o.viewportX) && m.y >= top &&
                      m.x < static_cast<float>(o.viewportX + o.viewportW) && m.y < top + static_cast<float>(o.viewportH);
  if (io.WantCaptureMouse || !inside) return;
  render::Camera& cam = state_.options.camera;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) cam.orbit(-0.3f * io.MouseDelta.x, 0.3f * io.MouseDelta.y);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    const float k = cam.distance * 0.0015f;
    cam.pan(-k * io.MouseDelta.x, k * io.MouseDelta.y);
  }
  if (io.MouseWheel != 0.0f) cam.zoom(std::pow(0.9f, io.MouseWheel));
}

void GuiSession::frame(double dt) {
  (void)context_->makeCurrent();
  context_->pollEvents();
  handleDrops(state_);
  pollModelJob(state_);
  pollDtwJob(state_);
  if (options_.syncJobs && state_.dtw.pending) {
    state_.dtwJob.wait();
    pollDtwJob(state_);
  }
  ImGuiIO& io = ImGui::GetIO();
  const int w = context_->width(), h = context_->height();
  if (platformReady_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    io.DeltaTime = static_cast<float>(dt > 0.0 ? dt : 1.0 / 60.0);
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  drawMainPanel(state_, io.DisplaySize.x, io.DisplaySize.y);
  drawTimeline(state_, io.DisplaySize.x, io.DisplaySize.y);
  // The 3D view: right of the panel, above the timeline (GL pixels, origin bottom left).
  const float sx = io.DisplaySize.x > 0 ? static_cast<float>(w) / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? static_cast<float>(h) / io.DisplaySize.y : 1.0f;
  ViewOptions& o = state_.options;
  o.viewportX = static_cast<int>(static_cast<float>(state_.panelWidth) * sx);
  o.viewportY = static_cast<int>(static_cast<float>(state_.timelineHeight) * sy);
  o.viewportW = std::max(1, w - o.viewportX);
  o.viewportH = std::max(1, h - o.viewportY);
  cameraInput();
  updateModel(state_);
  advance(state_.playback, platformReady_ ? static_cast<double>(io.DeltaTime) : dt);
  const float aspect = static_cast<float>(o.viewportW) / static_cast<float>(o.viewportH);
  buildScene(state_, aspect);
  // The 3D view is drawn into its own target and shown behind the panels.
  if (!view_->resize(o.viewportW, o.viewportH, 4)) state_.error("3D view: framebuffer incomplete");
  view_->bind();
  renderer_->draw(state_.scene, o.viewportW, o.viewportH);
  view_->resolve();
  const float top = io.DisplaySize.y - static_cast<float>(o.viewportY + o.viewportH) / sy;
  ImGui::GetBackgroundDrawList()->AddImage(
      reinterpret_cast<ImTextureID>(static_cast<intptr_t>(view_->texture())),
      ImVec2(static_cast<float>(o.viewportX) / sx, top),
      ImVec2(static_cast<float>(o.viewportX + o.viewportW) / sx, top + static_cast<float>(o.viewportH) / sy),
      ImVec2(0, 1), ImVec2(1, 0));
  ImGui::Render();

  context_->beginFrame();
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (state_.exporting.screenshotRequested) saveScreenshot();
  context_->endFrame();
}

void GuiSession::saveScreenshot() {
  state_.exporting.screenshotRequested = false;
  if (Status st = context_->readPixels(frameImage_); !st) {
    state_.error("screenshot: " + st.error().what());
    return;
  }
  if (Status st = render::writePng(state_.exporting.screenshotPath, frameImage_); !st) {
    state_.error("screenshot: " + st.error().what());
    return;
  }
  state_.info("wrote " + state_.exporting.screenshotPath);
}

Status GuiSession::lastFrame(Image& out) { return context_->readPixels(out); }

int runGui(const GuiOptions& runOptions) {
  GuiOptions options = runOptions;
  if (options.frames > 0) options.syncJobs = true;
  auto session = GuiSession::create(options);
  if (!session) {
    std::fprintf(stderr, "modemorph: %s\n", session.error().what().c_str());
    if (options.frames <= 0 && !haveDisplay()) {
      std::fprintf(stderr,
                   "modemorph: to run without a display: xvfb-run -a modemorph ..., or headless on OSMesa:\n"
                   "  modemorph gui --frames 30 --screenshot shot.png --offscreen\n");
    }
    return kExitInternal;
  }
  GuiSession& s = **session;
  s.startBuild();
  if (options.frames > 0) {
    if (Status st = s.waitForModel(); !st) {
      std::fprintf(stderr, "modemorph: %s\n", st.error().what().c_str());
      return kExitBadInput;
    }
    if (Status st = applyScripts(s.state(), options.sets); !st) {
      std::fprintf(stderr, "modemorph: %s\n", st.error().what().c_str());
      return kExitUsage;
    }
    for (int f = 0; f < options.frames; ++f) {
      if (f == options.frames - 1 && !options.screenshot.empty()) {
        s.state().exporting.screenshotPath = options.screenshot.string();
        s.state().exporting.screenshotRequested = true;
      }
      s.frame(1.0 / 30.0);
    }
    for (const Message& m : s.state().messages) {
      std::fprintf(m.error ? stderr : stdout, "%s%s\n", m.error ? "modemorph: " : "", m.text.c_str());
    }
    if (!options.screenshot.empty() && !std::filesystem::exists(options.screenshot)) return kExitWriteFailed;
    return kExitOk;
  }
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  auto last = std::chrono::steady_clock::now();
  while (!s.shouldClose() && gStopRequested == 0) {
    const auto now = std::chrono::steady_clock::now();
    s.frame(std::chrono::duration<double>(now - last).count());
    last = now;
  }
  return kExitOk;
}

}  // namespace mm::app
