// The viewer's files: screenshots (offscreen, any size), layout export, layout files, the optional zenity
// dialog, and window captures.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>
#include <thread>

#include "algo/output/report.h"
#include "algo/output/run_files.h"
#include "app/viewer/viewer_app.h"
#include "engine/image.h"
#include "util/file_util.h"

namespace ql {

bool ViewerApp::saveScreenshot(const ScreenshotOptions& shot, const std::string& path, std::string* error) {
  try {
    DrawStyle style = style_;
    style.pixelScale = 1.0f;
    Image img = renderScreenshot(*renderer_, camera_, style, shot);
    writePng(path, img);
    saveCamera(path + ".view.json", camera_); // the view next to the image, so other figures can share it
    statusLine_ = "wrote " + path;
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

void ViewerApp::exportLayout(const std::string& dir) {
  if (!mesh_) return;
  try {
    SolverOptions o;
    o.forceIn = fixings_.in();
    o.forceOut = fixings_.out();
    ReportInfo info;
    info.file = mesh_->source;
    info.loadMs = mesh_->loadMs;
    std::string report = buildReport(*mesh_->pipeline, solution_.get(), o, info);
    writeRunFiles(dir, *mesh_->pipeline, solution_.get(), o, report);
    statusLine_ = "exported the layout files into " + dir;
  } catch (const std::exception& e) {
    showError("export: " + std::string(e.what()));
  }
}

void ViewerApp::saveLayoutFile(const std::string& path) {
  if (!mesh_) return;
  LayoutFile f;
  f.mesh = mesh_->source;
  f.alphaMilli = request_.alphaMilli;
  f.length = mesh_->pipeline->lengthMode();
  f.family = mesh_->pipeline->family();
  f.fixingsText = fixings_.toText();
  if (solution_) f.selection = solution_->solver.best;
  try {
    writeFileAtomically(path, f.toText());
    statusLine_ = "saved " + path;
  } catch (const std::exception& e) {
    showError(e.what());
  }
}

void ViewerApp::loadLayoutFile(const std::string& path) {
  try {
    LayoutFile f = LayoutFile::fromText(readWholeFile(path));
    pendingLayout_ = std::make_unique<LayoutFile>(f);
    request_.candidates.length = f.length; // candidate ids are the same in both modes
    request_.candidates.family = f.family; // the fixings' and selection's ids are those of this family
    openMesh(f.mesh); // the fixings and alpha are applied when the mesh arrives
  } catch (const std::exception& e) {
    showError(messageNamingPath(path, e.what()));
  }
}

void ViewerApp::startZenity() {
  {
    std::lock_guard<std::mutex> lock(zenity_->mutex);
    if (zenity_->running) return;
    zenity_->running = true;
  }
  std::thread([state = zenity_] {
    std::string result;
    if (FILE* p = popen("zenity --file-selection --title='Open a quad mesh' 2>/dev/null", "r")) {
      char buf[4096];
      while (fgets(buf, sizeof buf, p))
        result += buf;
      pclose(p);
    }
    while (!result.empty() && (result.back() == '\n' || result.back() == '\r'))
      result.pop_back();
    std::lock_guard<std::mutex> lock(state->mutex);
    state->result = result;
    state->done = true;
    state->running = false;
    glfwPostEmptyEvent();
  }).detach();
}

void ViewerApp::captureWindow(const std::string& path) {
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  Image img;
  img.width = fbW;
  img.height = fbH;
  img.rgba.resize(size_t(fbW) * size_t(fbH) * 4);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.ReadBuffer(GL_BACK);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, fbW, fbH, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  flipRows(img);
  for (size_t i = 3; i < img.rgba.size(); i += 4)
    img.rgba[i] = 255;
  try {
    writePng(path, img);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quadlayout: %s\n", e.what());
  }
}

} // namespace ql
