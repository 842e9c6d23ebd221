// GuiSession set-up and shut-down: the GL context (window or OSMesa), the renderer and the 3D view's target,
// ImGui with its back ends, settings persistence, the input callbacks; the model build it starts.
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <iterator>
#include <optional>

#include "app/gui/gui_app.h"
#include "app/gui/gui_input.h"
#include "app/gui/gui_settings.h"
#include "app/gui/model_view.h"
#include "app/shared/builtin_dataset.h"
#include "core/base/parallel.h"
#include "render/context.h"
#include "render/framebuffer.h"
#include "render/renderer.h"

namespace mm::app {
namespace {

std::optional<AppState::Tab> tabNamed(const std::string& name) {
  static constexpr std::pair<const char*, AppState::Tab> kTabs[] = {{"morph", AppState::Tab::kMorph},
                                                                    {"truncation", AppState::Tab::kTruncation},
                                                                    {"dtw", AppState::Tab::kDtw},
                                                                    {"plots", AppState::Tab::kPlots},
                                                                    {"files", AppState::Tab::kFiles}};
  for (const auto& [n, tab] : kTabs) {
    if (name == n) return tab;
  }
  return std::nullopt;
}

void styleImGui() {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;
}

}  // namespace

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
  co.samples = 1;  // ImGui needs no multisampling; the 3D view has its own 4x target (view_)
  co.title = "modemorph";
  auto ctx = render::createContext(co);
  if (!ctx) return ctx.error();
  context_ = std::move(ctx.value());
  auto renderer = render::Renderer::create();
  if (!renderer) return renderer.error();
  renderer_ = std::move(renderer.value());
  view_ = std::make_unique<render::Framebuffer>();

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
  if (!options.tab.empty()) {
    state_.requestedTab = tabNamed(options.tab);
    if (!state_.requestedTab) {
      std::string message = "--tab: expected morph, truncation, dtw, plots or files, got '";
      message += options.tab;
      message += "'";
      return makeError(message);
    }
  }
  state_.pendingScripts = headless ? std::vector<std::string>{} : options.sets;
  styleImGui();
  if (!useOffscreen) {
    GLFWwindow* window = context_->window();
    installInputCallbacks(window, state_);  // before ImGui's back end, which chains to them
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
    return buildMorphModel(*m, progress, cancel, backgroundWorkerCount());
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

void GuiSession::queueScript(std::vector<ScriptedEvent> events) {
  for (ScriptedEvent& e : events) e.frame += static_cast<int>(frameIndex_);
  script_.insert(script_.end(), std::make_move_iterator(events.begin()), std::make_move_iterator(events.end()));
  std::stable_sort(script_.begin() + static_cast<long>(scriptNext_), script_.end(),
                   [](const ScriptedEvent& a, const ScriptedEvent& b) { return a.frame < b.frame; });
}

bool GuiSession::shouldClose() const { return context_->shouldClose(); }

Status GuiSession::lastFrame(Image& out) { return context_->readPixels(out); }

}  // namespace mm::app
