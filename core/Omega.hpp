// Omega: the program-wide singleton that owns the scenes and runs the simulation loop in a thread.
#pragma once
#include <exception>

#include "core/Scene.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace yade {

class Omega {
public:
	static Omega& instance();

	// scenes
	std::vector<std::shared_ptr<Scene>> scenes;
	int                                 currentScene = 0;
	const std::shared_ptr<Scene>&       scene() const { return scenes[currentScene]; }
	void                                setScene(const std::shared_ptr<Scene>& s);  // replaces the current one
	std::shared_ptr<Scene>              newScene() const;                           // a fresh scene with default tags (and setUpNewScene)
	std::function<void(Scene&)>         setUpNewScene;  // what else a new scene gets (the Python layer: the default engines)
	std::string                         sceneFile;                                  // O.filename

	// the loop
	void run(long nSteps = -1);  // starts the loop thread and returns
	void pause();                // stops after the current step; from the loop thread, just requests it
	void wait();                 // blocks until the loop has stopped; rethrows an error raised in the loop
	bool waitFor(double seconds);  // like wait(), but gives up after `seconds`; true if stopped
	void step(int ownInside = 0);  // one step in the calling thread (ownInside: accesses of the caller's own, which it waits not for)
	bool isRunning() const { return running; }
	bool inLoopThread() const { return loopThreadId.load() == std::this_thread::get_id(); }
	Real realTime() const;       // seconds since start (or since resetTime)
	void resetTime();
	// held while a step runs (by the loop thread or step())
	std::recursive_mutex stepMutex;

	// ---- accesses from Python while the loop runs (doc/DESIGN.md, "Python against the loop") ----
	// Every entry point from Python into the scene is an access (py/pyAccess.hpp: SceneAccess). An access runs only
	// while no step does. It counts itself in accessesInside, then looks at parkState: if the loop is active (running,
	// or step() in another thread) and not parked, it takes itself out again, asks the loop to park (accessRequests)
	// and waits, the interpreter released. The loop parks between two steps while accesses ask or are in progress;
	// it serves them for a slice of time (at least 1 ms, or as long as its last step took) or until none has come for
	// a linger time, then closes (new accesses wait for the next park), waits for the accesses in progress to end and
	// takes its next step. The count comes before the look in an access, the close before the count's look in the
	// loop (sequentially consistent atomics): one of the two always sees the other.
	enum ParkState { notParked = 0, isParked = 1, closing = 2 };
	std::atomic<int>  accessesInside { 0 }, accessRequests { 0 }, parkState { notParked };
	std::atomic<long> accessCount { 0 };  // accesses served in parks (the loop lingers while they come)
	// the loop thread, or a thread inside step(): accesses from it are part of the step and need no protocol
	bool              stepsHere() const { return loopThreadId.load() == std::this_thread::get_id() || stepThreadId.load() == std::this_thread::get_id(); }
	// a step may run: the loop runs, or step() is in progress
	bool              active() const { return running.load() || stepThreadId.load() != std::thread::id(); }
	// an access waits (not holding the interpreter: the Python layer releases it around this call) until the loop is
	// parked (and not closing) or not active
	void              waitParked();
	// an access ended or took itself out (accessesInside decremented): wakes a parked loop waiting for it
	void              accessEnded();
	long              parks = 0;  // how often the loop parked (for tests)
	// where the loop stopped on an exception: its message (empty when none)
	std::string          loopError;
	// the loop's exception itself when it was C++'s (re-raised by wait() with its own type: a functor's ValueError
	// reaches Python as ValueError); a Python error inside the loop is re-raised as RuntimeError with its description
	std::exception_ptr   loopException;
	// hook that turns an exception in the loop into a message, set by the Python layer (to fetch tracebacks)
	std::function<std::string()> describePythonError;
	// hook that runs a Python command in __main__ (an engine's doneHook), set by the Python layer; an error in it
	// is thrown as runtime_error naming `who`
	std::function<void(const std::string& command, const std::string& who)> runPythonCommand;

	std::chrono::steady_clock::time_point startTime = std::chrono::steady_clock::now();
	// OpenMP threads of the simulation (yade -j); applied in every thread that runs steps
	int  numThreads = 1;
	void setNumThreads(int n);
	~Omega();

private:
	Omega();
	void                    loop();
	// between two steps, when an access waits or is in progress: parks until none is (see above); false if the loop
	// must stop instead (stopRequested and stopOnRequest), nothing run. ownInside: accesses of the calling thread
	bool                    park(bool stopOnRequest, int ownInside = 0);
	bool                    accessPending() const { return accessesInside.load() || accessRequests.load(); }
	std::chrono::steady_clock::duration lastStep { 0 };  // how long the loop's last step took (the park's slice)
	void                    wakeAccesses();  // notifies accesses waiting in waitParked
	std::thread             thread;
	std::atomic<bool>       running { false }, stopRequested { false };
	std::atomic<std::thread::id> loopThreadId, stepThreadId;
	std::mutex              parkMutex;
	std::condition_variable parkCv;
	std::mutex              runMutex;
	std::condition_variable stoppedCv;
	std::chrono::steady_clock::time_point speedT0;
	long                    speedIter0 = 0;
};

}  // namespace yade
