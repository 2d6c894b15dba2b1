// WorkerGate without a master (deterministic mode off: its answers are no-ops): the worker runs as soon as
// there is work, an owed answer is settled whenever no work is left, and a stop ends the wait.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "rattle_ros/deterministic_mode.h"

namespace rattle {
namespace {

TEST(WorkerGate, PacedRunsAsSoonAsThereIsWork) {
  DeterministicMode mode;  // not started: paced
  WorkerGate gate(&mode);
  std::mutex mutex;
  std::condition_variable wake;
  std::unique_lock<std::mutex> lock(mutex);
  EXPECT_TRUE(gate.WaitForWork(
      &lock, &wake, [] { return false; }, [] { return true; }));
  EXPECT_TRUE(lock.owns_lock());
}

TEST(WorkerGate, AnOwedAnswerIsSettledWhenNoWorkIsLeftThenStopEndsTheWait) {
  DeterministicMode mode;
  WorkerGate gate(&mode);
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  bool work = false;
  {
    std::lock_guard<std::mutex> guard(mutex);
    gate.Owe(ros::Time(1.0));
    EXPECT_TRUE(gate.owed());
  }
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::lock_guard<std::mutex> guard(mutex);
    stop = true;
    wake.notify_all();
  });
  std::unique_lock<std::mutex> lock(mutex);
  EXPECT_FALSE(gate.WaitForWork(
      &lock, &wake, [&] { return stop; }, [&] { return work; }));
  EXPECT_FALSE(gate.owed());  // settled before waiting
  lock.unlock();
  stopper.join();
}

TEST(WorkerGate, WorkWaitsForItsNotification) {
  DeterministicMode mode;
  WorkerGate gate(&mode);
  std::mutex mutex;
  std::condition_variable wake;
  bool work = false;
  std::thread producer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::lock_guard<std::mutex> guard(mutex);
    work = true;
    wake.notify_one();
  });
  std::unique_lock<std::mutex> lock(mutex);
  EXPECT_TRUE(gate.WaitForWork(
      &lock, &wake, [] { return false; }, [&] { return work; }));
  EXPECT_TRUE(work);
  lock.unlock();
  producer.join();
}

}  // namespace
}  // namespace rattle

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
