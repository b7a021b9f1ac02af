// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Progress: progress lines on stderr for the steps of toon-render that can take
 * long (reading a file, extracting its surface, rendering), and silence for the ones that do
 * not.
 *
 * A Step prints nothing when it ends within the delay (default one second). Once the delay has
 * passed it prints "toon-render: <step> ..." (from a watchdog thread, so that a step that
 * reports no progress, like a render, is announced too), then at most once a second
 * "toon-render: <step>: 40%" from the vtkCommand::ProgressEvent of the algorithms it watches,
 * and, when it ends, "toon-render: <step>: done in 2.4 s".
 *
 * A step made of counted parts (the frames of a camera path) reports them with Count(): once
 * the delay has passed, "toon-render: <step>: frame 12 of 30, 4.1 s left" after the first
 * part that ends and then at most once a second, the time left estimated from the parts so far.
 *
 * The delay can be changed with the environment variable TOON_RENDER_PROGRESS_DELAY (seconds),
 * which the tests set to 0 to see the lines without a large file.
 */
#ifndef ToonRenderProgress_h
#define ToonRenderProgress_h

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkObject;

namespace toonrender
{
class Progress
{
public:
  /// The delay from TOON_RENDER_PROGRESS_DELAY, or one second.
  Progress();

  double GetDelay() const { return this->Delay; }

  class Step
  {
  public:
    Step(Progress& progress, std::string what);
    ~Step();
    Step(const Step&) = delete;
    Step& operator=(const Step&) = delete;

    /// Prints the algorithm's ProgressEvent while this step lasts.
    void Watch(vtkAlgorithm* algorithm);

    /// Says that `done` of `total` parts (frames) are done.
    void Count(int done, int total);

  private:
    using Clock = std::chrono::steady_clock;

    void OnProgress(vtkObject* caller, unsigned long event, void* callData);
    double Elapsed() const;

    Progress& Owner;
    std::string What;
    Clock::time_point Start;
    double LastPrint = -1e9;
    double LastCount = -1e9;
    bool Announced = false;
    bool Done = false;
    std::mutex Mutex;
    std::condition_variable Finished;
    std::thread Watchdog;
    std::vector<std::pair<vtkAlgorithm*, unsigned long>> Observers;
  };

private:
  double Delay = 1.0;
};
}

#endif
