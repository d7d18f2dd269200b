// Other work on this process's CPUs (OtherCpuUse.hpp): /proc/stat parsed per CPU of the mask,
// this process's own time subtracted, short intervals giving no answer; and a live reading in
// range.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "core/util/OtherCpuUse.hpp"
#include "core/util/UsableCores.hpp"

namespace fsci::core {
namespace {

// The layout of /proc/stat (Linux 5.x): user nice system idle iowait irq softirq steal guest
// guest_nice.
const std::string kStat =
    "cpu  300 50 100 900 10 0 5 0 0 0\n"
    "cpu0 100 0 50 400 5 0 5 0 0 0\n"
    "cpu1 200 50 50 500 5 0 0 0 0 0\n"
    "cpu12 7 0 0 1 0 0 0 0 0 0\n"
    "intr 123 0 0\n"
    "ctxt 99\n";

TEST(OtherCpuUse, ParsesTheCpusOfTheMaskOnly) {
  const CpuTicks both = parse_proc_stat(kStat, {0, 1});
  EXPECT_DOUBLE_EQ(both.busy, 100 + 50 + 5 + 200 + 50 + 50);
  EXPECT_DOUBLE_EQ(both.total, both.busy + 405 + 505);
  const CpuTicks one = parse_proc_stat(kStat, {1});
  EXPECT_DOUBLE_EQ(one.busy, 300);
  EXPECT_DOUBLE_EQ(parse_proc_stat(kStat, {12}).busy, 7);  // "cpu12", not "cpu1"
  EXPECT_DOUBLE_EQ(parse_proc_stat(kStat, {5}).total, 0);  // not in the text
}

TEST(OtherCpuUse, SubtractsThisProcessAndScalesByTheInterval) {
  // Two CPUs over 1 s (100 ticks each, 200 in all): 150 busy ticks, 0.5 s of them ours.
  const CpuTicks a{1000, 5000}, b{1150, 5200};
  const auto o = OtherCpuUse::others(a, b, 2.0, 2.5, 2, 100.0);
  ASSERT_TRUE(o.has_value());
  EXPECT_DOUBLE_EQ(*o, 1.0);  // (150 - 50) / 100: one core's worth
  // All the busy time was ours: nothing else ran (and rounding never goes below zero).
  EXPECT_DOUBLE_EQ(*OtherCpuUse::others(a, b, 2.0, 3.6, 2, 100.0), 0.0);
  // 0.1 s per CPU: too short for 10-ms ticks.
  EXPECT_FALSE(OtherCpuUse::others(a, CpuTicks{1010, 5020}, 0, 0, 2, 100.0).has_value());
}

TEST(OtherCpuUse, LiveReadingIsWithinTheMask) {
  const UsableCores u = usable_cores();
  OtherCpuUse use(u.cpus);
  EXPECT_FALSE(use.since_last().has_value());  // no time has passed
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto o = use.since_last();
  ASSERT_TRUE(o.has_value());
  EXPECT_GE(*o, 0.0);
  EXPECT_LE(*o, u.cpus.size() + 0.25);  // tick rounding
}

}  // namespace
}  // namespace fsci::core
