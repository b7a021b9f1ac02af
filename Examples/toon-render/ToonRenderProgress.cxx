// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderProgress.h"

#include "ToonRenderCrashGuard.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace toonrender
{
namespace
{
/// Progress lines after the first come at most this often, in seconds.
constexpr double ProgressInterval = 1.0;
}

//------------------------------------------------------------------------------
Progress::Progress()
{
  if (const char* text = std::getenv("TOON_RENDER_PROGRESS_DELAY"))
  {
    char* end = nullptr;
    const double delay = std::strtod(text, &end);
    if (end != text && std::isfinite(delay) && delay >= 0.0)
    {
      this->Delay = delay;
    }
  }
}

//------------------------------------------------------------------------------
Progress::Step::Step(Progress& progress, std::string what)
  : Owner(progress)
  , What(std::move(what))
  , Start(Clock::now())
{
  crashguard::SetStep(this->What);
  this->Watchdog = std::thread(
    [this]()
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      const auto delay = std::chrono::duration<double>(this->Owner.Delay);
      if (!this->Finished.wait_for(lock, delay, [this]() { return this->Done; }) &&
        !this->Announced)
      {
        this->Announced = true;
        this->LastPrint = this->Elapsed();
        std::cerr << "toon-render: " << this->What << " ..." << std::endl;
      }
    });
}

//------------------------------------------------------------------------------
Progress::Step::~Step()
{
  for (const auto& observer : this->Observers)
  {
    observer.first->RemoveObserver(observer.second);
  }
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Done = true;
  }
  this->Finished.notify_all();
  this->Watchdog.join();
  crashguard::SetStep("");
  if (this->Announced)
  {
    std::ostringstream line;
    line << "toon-render: " << this->What << ": done in " << std::fixed << std::setprecision(1)
         << this->Elapsed() << " s";
    std::cerr << line.str() << std::endl;
  }
}

//------------------------------------------------------------------------------
void Progress::Step::Watch(vtkAlgorithm* algorithm)
{
  if (algorithm)
  {
    const unsigned long tag =
      algorithm->AddObserver(vtkCommand::ProgressEvent, this, &Progress::Step::OnProgress);
    this->Observers.emplace_back(algorithm, tag);
  }
}

//------------------------------------------------------------------------------
void Progress::Step::OnProgress(vtkObject*, unsigned long, void* callData)
{
  const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
  std::lock_guard<std::mutex> lock(this->Mutex);
  const double now = this->Elapsed();
  if (now < this->Owner.Delay || now - this->LastPrint < ProgressInterval)
  {
    return;
  }
  this->Announced = true;
  this->LastPrint = now;
  std::cerr << "toon-render: " << this->What << ": "
            << static_cast<int>(std::lround(100.0 * fraction)) << "%" << std::endl;
}

//------------------------------------------------------------------------------
void Progress::Step::Count(int done, int total)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  const double now = this->Elapsed();
  if (done <= 0 || done >= total || now < this->Owner.Delay ||
    now - this->LastCount < ProgressInterval)
  {
    return;
  }
  this->Announced = true;
  this->LastCount = now;
  const double left = now / done * (total - done);
  std::ostringstream line;
  line << "toon-render: " << this->What << ": frame " << done << " of " << total << ", "
       << std::fixed << std::setprecision(1) << left << " s left";
  std::cerr << line.str() << std::endl;
}

//------------------------------------------------------------------------------
double Progress::Step::Elapsed() const
{
  return std::chrono::duration<double>(Clock::now() - this->Start).count();
}
}
