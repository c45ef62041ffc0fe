#include "core/Omega.hpp"

#include <iostream>
#include <omp.h>

namespace yade {

Omega& Omega::instance() {
	static Omega o;
	return o;
}

Omega::Omega() { scenes.push_back(newScene()); }

Omega::~Omega() {
	stopRequested = true;
	if (thread.joinable()) thread.join();
}

std::shared_ptr<Scene> Omega::newScene() const {
	auto s = std::make_shared<Scene>();
	s->fillDefaultTags();
	return s;
}

void Omega::setScene(const std::shared_ptr<Scene>& s) {
	std::lock_guard<std::recursive_mutex> lock(stepMutex);
	scenes[currentScene] = s;
}

Real Omega::realTime() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime).count(); }

void Omega::resetTime() {
	std::lock_guard<std::recursive_mutex> lock(stepMutex);
	scene()->iter = 0;
	scene()->time = 0;
	startTime     = std::chrono::steady_clock::now();
}

void Omega::setNumThreads(int n) {
	numThreads = std::max(1, n);
	omp_set_num_threads(numThreads);
}

void Omega::step() {
	if (running && !inLoopThread()) throw std::runtime_error("O.step(): the simulation is running; call O.pause() first.");
	std::lock_guard<std::recursive_mutex> lock(stepMutex);
	scene()->moveToNextTimeStep();
}

void Omega::run(long nSteps) {
	std::lock_guard<std::mutex> l(runMutex);
	if (running) return;
	if (thread.joinable()) thread.join();
	if (nSteps > 0) scene()->stopAtIter = scene()->iter + nSteps;
	loopError.clear();
	stopRequested = false;
	running       = true;
	thread        = std::thread([this] { loop(); });
}

void Omega::loop() {
	loopThreadId = std::this_thread::get_id();
	omp_set_num_threads(numThreads);  // OpenMP settings are per thread: the loop thread needs its own
	speedT0      = std::chrono::steady_clock::now();
	speedIter0   = scene()->iter;
	try {
		while (!stopRequested) {
			std::shared_ptr<Scene> s;
			{
				std::lock_guard<std::recursive_mutex> lock(stepMutex);
				s = scene();
				s->moveToNextTimeStep();
			}
			auto   now = std::chrono::steady_clock::now();
			double dtR = std::chrono::duration<double>(now - speedT0).count();
			if (dtR > .5) {
				s->speed   = (s->iter - speedIter0) / dtR;
				speedT0    = now;
				speedIter0 = s->iter;
			}
			if (s->stopAtIter > 0 && s->iter >= s->stopAtIter) break;
			if (s->stopAtTime > 0 && s->time >= s->stopAtTime) break;
		}
	} catch (std::exception& e) {
		loopError = e.what();
		if (describePythonError) {
			std::string py = describePythonError();
			if (!py.empty()) loopError = py;
		}
		std::cerr << "Yade: the simulation loop stopped on an exception at iteration " << scene()->iter << ":\n" << loopError << std::endl;
	}
	loopThreadId = std::thread::id();
	{
		std::lock_guard<std::mutex> l(runMutex);
		running = false;
	}
	stoppedCv.notify_all();
}

void Omega::pause() {
	stopRequested = true;
	if (inLoopThread()) return;
	std::unique_lock<std::mutex> l(runMutex);
	stoppedCv.wait(l, [this] { return !running; });
	if (thread.joinable()) thread.join();
}

bool Omega::waitFor(double seconds) {
	if (inLoopThread()) throw std::runtime_error("O.wait() called from inside the simulation loop would never return.");
	{
		std::unique_lock<std::mutex> l(runMutex);
		if (!stoppedCv.wait_for(l, std::chrono::duration<double>(seconds), [this] { return !running; })) return false;
	}
	wait();
	return true;
}

void Omega::wait() {
	if (inLoopThread()) throw std::runtime_error("O.wait() called from inside the simulation loop would never return.");
	{
		std::unique_lock<std::mutex> l(runMutex);
		stoppedCv.wait(l, [this] { return !running; });
	}
	{
		std::lock_guard<std::mutex> l(runMutex);
		if (thread.joinable() && !running) thread.join();
	}
	if (!loopError.empty()) {
		std::string e = loopError;
		loopError.clear();
		throw std::runtime_error(e);
	}
}

}  // namespace yade
