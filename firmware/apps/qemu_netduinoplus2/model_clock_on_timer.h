// The sample clock of the emulated board: a hardware sample clock (SysTick there) paces the model. Every timer tick is one
// sample period of model time (ModelSampleClock::Advance), exactly as one SimulatedDevice::Step() is on the
// host; so the model sees the same sequence of periods whatever the pacing, and the readings are the host
// simulator's, bit for bit.
#pragma once

#include <cstdint>

#include "magav/hal/sample_clock.h"
#include "magav/model/model_sample_clock.h"

namespace magav::apps {

class ModelClockOnTimer final : public hal::SampleClock {
 public:
  // More ticks than this in one poll are not simulated (the firmware drops beyond 64 anyway).
  static constexpr uint32_t kMaxTicksPerTake = 1024;

  ModelClockOnTimer(hal::SampleClock& timer, model::ModelSampleClock& model) : timer_(timer), model_(model) {}

 private:
  hal::Status DoStart(uint32_t rate_hz) override {
    const hal::Status status = model_.Start(rate_hz);
    return status == hal::Status::kOk ? timer_.Start(rate_hz) : status;
  }
  void DoStop() override {
    timer_.Stop();
    model_.Stop();
  }
  uint32_t DoTakeTicks() override {
    const uint32_t ticks = timer_.TakeTicks();
    for (uint32_t t = 0; t < ticks && t < kMaxTicksPerTake; ++t) model_.Advance();
    return model_.TakeTicks();
  }

  hal::SampleClock& timer_;
  model::ModelSampleClock& model_;
};

}  // namespace magav::apps
