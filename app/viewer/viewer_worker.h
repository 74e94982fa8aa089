// Background work of the viewer, GL-free so it is unit-tested (also under ThreadSanitizer): loading a mesh and
// building its pipeline, solving, and building stage scenes. One job at a time per lane, the newest request of
// a kind replaces an older queued one, a running solve is cancelled through SolverOptions::cancel, and results
// cross threads as shared_ptr<const ...> in a mutex-guarded mailbox. The main thread only uploads.
#pragma once
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "algo/pipeline/pipeline.h"
#include "app/scene/render_scene.h"

namespace ql {

// One worker thread running queued jobs one at a time. Each job kind has one queue slot (a newer job of the
// kind replaces the queued one); queued jobs run in kind order (kind 0 first).
class JobLane {
public:
  using Job = std::function<void(const std::atomic<bool>& cancel)>;
  explicit JobLane(int kinds);
  ~JobLane(); // cancels the running job, drops queued ones, joins
  JobLane(const JobLane&) = delete;
  JobLane& operator=(const JobLane&) = delete;

  // Queues `job` in the slot of `kind`, replacing what was queued there.
  void post(int kind, Job job);
  // Removes the queued job of `kind`, if any.
  void drop(int kind);
  // Asks the running job to stop when it is of `kind` (kind < 0: whatever runs).
  void cancelRunning(int kind = -1);
  // True when nothing runs and nothing is queued.
  bool idle() const;
  // Blocks until idle (for tests and shutdown).
  void waitIdle();

private:
  void loop();
  mutable std::mutex mutex_;
  std::condition_variable wake_, idleCv_;
  std::vector<Job> slots_;
  int runningKind_ = -1;
  std::shared_ptr<std::atomic<bool>> runningCancel_;
  bool stop_ = false;
  std::thread thread_;
};

// A loaded mesh with everything built from it (immutable, shared between threads).
struct LoadedMesh {
  int generation = 0; // increases with every load request
  std::string source; // the path, or "default"
  std::string name;   // for the title bar
  std::shared_ptr<const LayoutPipeline> pipeline;
  std::shared_ptr<const MeshDisplay> display;
  double loadMs = 0, pipelineMs = 0;
  int motorcyclePatches = 0; // patches of the motorcycle T-layout (navigator count)
};

struct LoadOutcome {
  int generation = 0;
  std::string source;
  std::shared_ptr<const LoadedMesh> mesh; // null on failure
  std::string error;                      // one line, when the load failed
};

struct SolveRequest {
  int64_t alphaMilli = 1000;
  std::vector<int> forceIn, forceOut;
  int fixingsRevision = 0; // the FixingsModel revision it was made from
  int threads = 1;         // SolverOptions::threads (the solution does not depend on it)
};

struct SolveOutcome {
  int meshGeneration = 0;
  int solveId = 0; // increases with every solve request
  SolveRequest request;
  std::shared_ptr<const LayoutSolution> solution; // null when failed; when cancelled, the best found so far
  bool cancelled = false;
  std::string error;
  double ms = 0;
};

struct SceneOutcome {
  int meshGeneration = 0;
  int solveId = 0; // the solution the scene was built from (0: none)
  int sceneId = 0; // increases with every scene request
  StageView view;
  std::shared_ptr<const StageScene> scene; // null on failure
  std::string error;
  double ms = 0;
};

// Live progress of the running solve (atomics: read from any thread without locking).
struct SolveProgress {
  std::atomic<bool> running{false};
  std::atomic<int64_t> nodes{0}, incumbent{0}, bound{0};
};

class ViewerWorker {
public:
  // `wake` is called from worker threads after a result is posted or progress changed (e.g. glfwPostEmptyEvent).
  explicit ViewerWorker(std::function<void()> wake = {});
  ~ViewerWorker();

  // Loads a new mesh (built by `make`, which may throw InputError) and builds its pipeline and display.
  // Cancels a running solve and drops queued solves: they belong to the old mesh. Returns the generation.
  int requestLoad(const std::string& source, std::function<Mesh()> make, CandidateOptions options = {});
  // Solves `mesh` for the request; cancels a running solve and replaces a queued one. Returns the solve id.
  int requestSolve(std::shared_ptr<const LoadedMesh> mesh, const SolveRequest& request);
  // Builds the scene of `view` (the newest request replaces a queued one). Returns the scene id.
  int requestScene(std::shared_ptr<const LoadedMesh> mesh, std::shared_ptr<const LayoutSolution> solution, int solveId,
                   const StageView& view);
  // Cancels the running solve, if any.
  void cancelSolve();

  // The newest outcome of each kind since the last take (older ones are replaced, never queued).
  std::optional<LoadOutcome> takeLoad();
  std::optional<SolveOutcome> takeSolve();
  std::optional<SceneOutcome> takeScene();

  bool loading() const { return loading_.load(); }
  bool solving() const { return progress_.running.load(); }
  const SolveProgress& progress() const { return progress_; }
  // Blocks until both lanes are idle (tests).
  void waitIdle();

private:
  void notify();
  // Wakes at most every 100 ms for progress (results always wake): progress must not flood the UI thread.
  void notifyProgress();
  std::function<void()> wake_;
  std::atomic<int64_t> lastProgressWakeMs_{0};
  std::mutex mailboxMutex_;
  std::optional<LoadOutcome> load_;
  std::optional<SolveOutcome> solve_;
  std::optional<SceneOutcome> scene_;
  std::atomic<int> generation_{0}, solveId_{0}, sceneId_{0};
  std::atomic<bool> loading_{false};
  SolveProgress progress_;
  JobLane compute_{2}; // kind 0: load, kind 1: solve
  JobLane scenes_{1};
};

} // namespace ql
