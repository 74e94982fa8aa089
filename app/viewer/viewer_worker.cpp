#include "app/viewer/viewer_worker.h"

#include <chrono>

#include "algo/candidates/motorcycle.h"
#include "algo/core/error.h"

namespace ql {
namespace {

constexpr int kLoad = 0, kSolve = 1;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

// ---- JobLane -----------------------------------------------------------------------------------------------

JobLane::JobLane(int kinds) : slots_(size_t(kinds > 0 ? kinds : 1)) {
  thread_ = std::thread([this] { loop(); });
}

JobLane::~JobLane() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    for (Job& j : slots_)
      j = nullptr;
    if (runningCancel_) runningCancel_->store(true);
  }
  wake_.notify_all();
  thread_.join();
}

void JobLane::post(int kind, Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_.at(size_t(kind)) = std::move(job);
  }
  wake_.notify_all();
}

void JobLane::drop(int kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  slots_.at(size_t(kind)) = nullptr;
}

void JobLane::cancelRunning(int kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (runningCancel_ && (kind < 0 || kind == runningKind_)) runningCancel_->store(true);
}

bool JobLane::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (runningKind_ >= 0) return false;
  for (const Job& j : slots_)
    if (j) return false;
  return true;
}

void JobLane::waitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idleCv_.wait(lock, [this] {
    if (runningKind_ >= 0) return false;
    for (const Job& j : slots_)
      if (j) return false;
    return true;
  });
}

void JobLane::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    int kind = -1;
    wake_.wait(lock, [&] {
      if (stop_) return true;
      for (size_t k = 0; k < slots_.size(); ++k)
        if (slots_[k]) {
          kind = int(k);
          return true;
        }
      return false;
    });
    if (stop_) return;
    Job job = std::move(slots_[size_t(kind)]);
    slots_[size_t(kind)] = nullptr;
    runningKind_ = kind;
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    runningCancel_ = cancel;
    lock.unlock();
    job(*cancel);
    job = nullptr; // release captured state outside the lock
    lock.lock();
    runningKind_ = -1;
    runningCancel_.reset();
    bool nowIdle = true;
    for (const Job& j : slots_)
      if (j) nowIdle = false;
    if (nowIdle) idleCv_.notify_all();
  }
}

// ---- ViewerWorker ------------------------------------------------------------------------------------------

ViewerWorker::ViewerWorker(std::function<void()> wake) : wake_(std::move(wake)) {}

ViewerWorker::~ViewerWorker() {
  compute_.cancelRunning();
  compute_.drop(kLoad);
  compute_.drop(kSolve);
  scenes_.drop(0);
  // The lanes' destructors join their threads (members are destroyed in reverse order: scenes_, compute_).
}

void ViewerWorker::notify() {
  if (wake_) wake_();
}

void ViewerWorker::notifyProgress() {
  const int64_t now =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
  int64_t last = lastProgressWakeMs_.load();
  if (now - last >= 100 && lastProgressWakeMs_.compare_exchange_strong(last, now)) notify();
}

int ViewerWorker::requestLoad(const std::string& source, std::function<Mesh()> make, CandidateOptions options) {
  const int generation = ++generation_;
  loading_.store(true);
  compute_.drop(kSolve);
  compute_.cancelRunning(kSolve);
  compute_.post(kLoad, [this, generation, source, make = std::move(make), options](const std::atomic<bool>&) {
    LoadOutcome out;
    out.generation = generation;
    out.source = source;
    try {
      auto t0 = std::chrono::steady_clock::now();
      auto mesh = std::make_shared<const Mesh>(make());
      double loadMs = msSince(t0);
      t0 = std::chrono::steady_clock::now();
      auto pipeline = std::make_shared<const LayoutPipeline>(mesh, options);
      auto display = std::make_shared<const MeshDisplay>(buildMeshDisplay(*mesh, pipeline->topology()));
      auto loaded = std::make_shared<LoadedMesh>();
      loaded->generation = generation;
      loaded->source = source;
      size_t slash = source.find_last_of('/');
      loaded->name = slash == std::string::npos ? source : source.substr(slash + 1);
      loaded->pipeline = pipeline;
      loaded->display = display;
      loaded->motorcyclePatches = traceMotorcycles(pipeline->topology()).numPatches();
      loaded->loadMs = loadMs;
      loaded->pipelineMs = msSince(t0);
      out.mesh = loaded;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mailboxMutex_);
      if (!load_ || load_->generation <= generation) load_ = std::move(out);
    }
    if (generation == generation_.load()) loading_.store(false);
    notify();
  });
  return generation;
}

int ViewerWorker::requestSolve(std::shared_ptr<const LoadedMesh> mesh, const SolveRequest& request) {
  const int id = ++solveId_;
  compute_.cancelRunning(kSolve);
  compute_.post(kSolve, [this, id, mesh, request](const std::atomic<bool>& cancel) {
    SolveOutcome out;
    out.meshGeneration = mesh->generation;
    out.solveId = id;
    out.request = request;
    progress_.nodes.store(0);
    progress_.incumbent.store(0);
    progress_.bound.store(0);
    progress_.running.store(true);
    auto t0 = std::chrono::steady_clock::now();
    try {
      SolverOptions o;
      o.forceIn = request.forceIn;
      o.forceOut = request.forceOut;
      o.threads = request.threads;
      o.recordSteps = true;
      o.cancel = &cancel;
      o.progress = [this](const SolverProgress& p) {
        progress_.nodes.store(p.nodes);
        progress_.incumbent.store(p.incumbent);
        progress_.bound.store(p.leastOpenBound);
        notifyProgress();
      };
      auto solution = std::make_shared<const LayoutSolution>(mesh->pipeline->solve(request.alphaMilli, o));
      // Cancelled means the search was cut short; a solve that finished before the cancel arrived is complete.
      out.cancelled = solution->solver.status == SolverStatus::Cancelled;
      out.solution = solution; // when cancelled: the best layout found so far (may have no ties)
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    out.ms = msSince(t0);
    progress_.running.store(false);
    {
      std::lock_guard<std::mutex> lock(mailboxMutex_);
      // A cancelled solve never hides the outcome of a newer one.
      if (!solve_ || solve_->solveId <= id) solve_ = std::move(out);
    }
    notify();
  });
  return id;
}

int ViewerWorker::requestScene(std::shared_ptr<const LoadedMesh> mesh, std::shared_ptr<const LayoutSolution> solution,
                               int solveId, const StageView& view) {
  const int id = ++sceneId_;
  scenes_.post(0, [this, id, mesh, solution, solveId, view](const std::atomic<bool>&) {
    SceneOutcome out;
    out.meshGeneration = mesh->generation;
    out.solveId = solveId;
    out.sceneId = id;
    out.view = view;
    auto t0 = std::chrono::steady_clock::now();
    try {
      out.scene =
          std::make_shared<const StageScene>(buildStageScene(*mesh->pipeline, *mesh->display, solution.get(), view));
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    out.ms = msSince(t0);
    {
      std::lock_guard<std::mutex> lock(mailboxMutex_);
      if (!scene_ || scene_->sceneId <= id) scene_ = std::move(out);
    }
    notify();
  });
  return id;
}

void ViewerWorker::cancelSolve() {
  compute_.drop(kSolve);
  compute_.cancelRunning(kSolve);
}

std::optional<LoadOutcome> ViewerWorker::takeLoad() {
  std::lock_guard<std::mutex> lock(mailboxMutex_);
  std::optional<LoadOutcome> out = std::move(load_);
  load_.reset();
  return out;
}

std::optional<SolveOutcome> ViewerWorker::takeSolve() {
  std::lock_guard<std::mutex> lock(mailboxMutex_);
  std::optional<SolveOutcome> out = std::move(solve_);
  solve_.reset();
  return out;
}

std::optional<SceneOutcome> ViewerWorker::takeScene() {
  std::lock_guard<std::mutex> lock(mailboxMutex_);
  std::optional<SceneOutcome> out = std::move(scene_);
  scene_.reset();
  return out;
}

void ViewerWorker::waitIdle() {
  compute_.waitIdle();
  scenes_.waitIdle();
}

} // namespace ql
