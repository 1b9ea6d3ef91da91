// The run loop against a scripted Simulation: output times hit exactly, stop requests write a last
// frame, instabilities are reported with their message and leave the frames already written.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <sstream>

#include "OutputSchedule.h"
#include "RunLoop.h"
#include "common/Error.h"

using namespace splat;

namespace {

/// Steps of constant dt, clamped to the step limit the way real solvers must do it.
class ScriptedSimulation : public Simulation {
 public:
  explicit ScriptedSimulation(double dt) : dt_(dt) {}
  void step() override {
    if (fail_at_ >= 0 && steps_ == fail_at_) throw InstabilityError(steps_, 7, "Pressure", "NaN");
    // A step that reaches the limit (within round-off) lands on it exactly.
    const bool hits = t_ + dt_ >= stepLimit() * (1 - 1e-12);
    last_ = hits ? stepLimit() - t_ : dt_;
    t_ = hits ? stepLimit() : t_ + dt_;
    ++steps_;
  }
  double time() const override { return t_; }
  long stepCount() const override { return steps_; }
  double lastDt() const override { return last_; }
  Frame frame() const override {
    Frame f;
    f.time = t_;
    f.step = steps_;
    return f;
  }
  Diagnostics diagnostics() const override { return {}; }
  DtStatistics dtStatistics() const override { return {}; }
  RunEstimate estimate() const override { return {}; }
  bool finished() const override { return finish_at_ >= 0 && steps_ >= finish_at_; }
  long fail_at_ = -1;
  long finish_at_ = -1;  ///< the model says "done" (e.g. the splat solidified) after this step

 private:
  double dt_, t_ = 0, last_ = 0;
  long steps_ = 0;
};

struct RecordingSink : FrameSink {
  std::vector<double> times;
  void write(const Frame& f, const Diagnostics&) override { times.push_back(f.time); }
};

Case timing(double end, double interval) {
  Case c;
  c.time.end = end;
  c.time.output_interval = interval;
  return c;
}

}  // namespace

TEST(RunLoop, FramesAtExactOutputTimes) {
  ScriptedSimulation sim(0.3e-7);  // does not divide the interval
  RecordingSink sink;
  const Case c = timing(1e-6, 0.25e-6);
  const RunResult r = runSimulation(sim, c, sink, {});
  EXPECT_EQ(r.end, RunEnd::Completed);
  ASSERT_EQ(sink.times.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(sink.times[k], k * 0.25e-6) << k;
  EXPECT_EQ(OutputSchedule(0.25e-6, 1e-6).count(), 5);
}

TEST(RunLoop, LastFrameAtEndWhenIntervalDoesNotDivide) {
  ScriptedSimulation sim(1e-8);
  RecordingSink sink;
  runSimulation(sim, timing(1e-6, 0.3e-6), sink, {});
  ASSERT_EQ(sink.times.size(), 5u);  // 0, 0.3, 0.6, 0.9, 1.0
  EXPECT_EQ(sink.times.back(), 1e-6);
}

TEST(RunLoop, StopRequestWritesALastFrame) {
  ScriptedSimulation sim(1e-8);
  RecordingSink sink;
  std::atomic<bool> stop{true};
  RunOptions o;
  o.stop = &stop;
  const RunResult r = runSimulation(sim, timing(1e-6, 0.25e-6), sink, o);
  EXPECT_EQ(r.end, RunEnd::Interrupted);
  ASSERT_EQ(sink.times.size(), 2u);  // the initial frame and the one at the stop
  EXPECT_EQ(sink.times.back(), sim.time());
}

TEST(RunLoop, InstabilityIsReportedAndEarlierFramesStay) {
  ScriptedSimulation sim(1e-8);
  sim.fail_at_ = 60;
  RecordingSink sink;
  const RunResult r = runSimulation(sim, timing(1e-6, 0.25e-6), sink, {});
  EXPECT_EQ(r.end, RunEnd::Unstable);
  EXPECT_NE(r.message.find("step 60"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("particle 7"), std::string::npos);
  EXPECT_NE(r.message.find("Pressure"), std::string::npos);
  EXPECT_EQ(sink.times.size(), 3u);  // 0, 0.25, 0.5 us written before step 60 (t = 0.6 us)
}

// A run that finishes between two outputs writes its final state (the solidified splat), and one
// that finishes on an output time does not write that frame twice.
TEST(RunLoop, FinishedRunWritesItsLastState) {
  ScriptedSimulation sim(1e-8);
  sim.finish_at_ = 37;  // t = 0.37 us, after the 0.25 us frame
  RecordingSink sink;
  EXPECT_EQ(runSimulation(sim, timing(1e-6, 0.25e-6), sink, {}).end, RunEnd::Finished);
  ASSERT_EQ(sink.times.size(), 3u);
  EXPECT_DOUBLE_EQ(sink.times.back(), 0.37e-6);
  ScriptedSimulation on_output(1e-8);
  on_output.finish_at_ = 50;  // t = 0.5 us, an output time
  RecordingSink sink2;
  runSimulation(on_output, timing(1e-6, 0.25e-6), sink2, {});
  ASSERT_EQ(sink2.times.size(), 3u);
  EXPECT_DOUBLE_EQ(sink2.times.back(), 0.5e-6);
}

TEST(RunLoop, StepLimit) {
  ScriptedSimulation sim(1e-8);
  RecordingSink sink;
  Case c = timing(1e-6, 0.25e-6);
  c.time.max_steps = 10;
  EXPECT_EQ(runSimulation(sim, c, sink, {}).end, RunEnd::StepLimit);
  EXPECT_EQ(sim.stepCount(), 10);
}

TEST(RunLoop, EtaCountsToThePhysicsEndWhenItComesFirst) {
  // 10 s for 10 % of time.end: 90 s to time.end; but half the splat is solid, and the run ends when
  // it all is: 10 s more.
  EXPECT_DOUBLE_EQ(etaSeconds(10.0, 0.1, 0.0), 90.0);
  EXPECT_DOUBLE_EQ(etaSeconds(10.0, 0.1, 0.5), 10.0);
  EXPECT_DOUBLE_EQ(etaSeconds(10.0, 0.5, 0.1), 10.0);
  EXPECT_DOUBLE_EQ(etaSeconds(10.0, 1.0, 0.0), 0.0);
  EXPECT_LT(etaSeconds(0.0, 0.0, 0.0), 0.0);  // nothing known yet
}

TEST(RunLoop, ProgressIntoALogIsOneLinePerUpdate) {
  ScriptedSimulation sim(1e-8);
  RecordingSink sink;
  std::ostringstream log;
  RunOptions o;
  o.progress = &log;
  o.progress_on_terminal = false;
  o.progress_interval_s = 0.0;  // every step
  runSimulation(sim, timing(1e-7, 5e-8), sink, o);
  const std::string s = log.str();
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;
  std::size_t lines = 0;
  for (char ch : s) lines += ch == '\n';
  EXPECT_GE(lines, 5u) << s;
  EXPECT_NE(s.find("% of time.end  t = "), std::string::npos) << s;
  EXPECT_NE(s.find("ETA ~"), std::string::npos) << s;
  std::ostringstream tty;
  o.progress = &tty;
  o.progress_on_terminal = true;
  ScriptedSimulation sim2(1e-8);
  runSimulation(sim2, timing(1e-7, 5e-8), sink, o);
  EXPECT_NE(tty.str().find('\r'), std::string::npos);
}
