// Omega: the program-wide singleton that owns the scenes and runs the simulation loop in a thread.
#pragma once

#include "core/Scene.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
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
	std::shared_ptr<Scene>              newScene() const;                           // a fresh scene with default tags
	std::string                         sceneFile;                                  // O.filename

	// the loop
	void run(long nSteps = -1);  // starts the loop thread and returns
	void pause();                // stops after the current step; from the loop thread, just requests it
	void wait();                 // blocks until the loop has stopped; rethrows an error raised in the loop
	bool waitFor(double seconds);  // like wait(), but gives up after `seconds`; true if stopped
	void step();                 // one step in the calling thread
	bool isRunning() const { return running; }
	bool inLoopThread() const { return loopThreadId == std::this_thread::get_id(); }
	Real realTime() const;       // seconds since start (or since resetTime)
	void resetTime();
	// held while a step runs; taken by structural changes from Python
	std::recursive_mutex stepMutex;
	// where the loop stopped on an exception: its message (empty when none)
	std::string          loopError;
	// hook that turns an exception in the loop into a message, set by the Python layer (to fetch tracebacks)
	std::function<std::string()> describePythonError;

	std::chrono::steady_clock::time_point startTime = std::chrono::steady_clock::now();
	// OpenMP threads of the simulation (yade -j); applied in every thread that runs steps
	int  numThreads = 1;
	void setNumThreads(int n);
	~Omega();

private:
	Omega();
	void                    loop();
	std::thread             thread;
	std::atomic<bool>       running { false }, stopRequested { false };
	std::thread::id         loopThreadId;
	std::mutex              runMutex;
	std::condition_variable stoppedCv;
	std::chrono::steady_clock::time_point speedT0;
	long                    speedIter0 = 0;
};

}  // namespace yade
