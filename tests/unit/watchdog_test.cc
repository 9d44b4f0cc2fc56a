// The watchdog's four symptoms, each with a message that names the cause and the knob.
#include <spall/base/exceptions.h>
#include <spall/time/watchdog.h>

#include <gtest/gtest.h>

#include <limits>

namespace
{
  using spall::time::EnergyLedger;
  using spall::time::FastestPoint;
  using spall::time::Watchdog;

  /** The message of the check at step 100, or "" if it passes. */
  std::string
  verdict (Watchdog &guard, const EnergyLedger &now, const FastestPoint &fastest, const bool finite = true)
  {
    try
      {
        guard.check (now, finite, fastest, 100, 1e-3);
      }
    catch (const spall::base::UnstableRun &e)
      {
        return e.what ();
      }
    return "";
  }

  // 1 J of kinetic energy at the start, kept: a balanced run.
  const EnergyLedger balanced{1., 0., 0., 0.};

  FastestPoint
  de (const double kinetic_energy, const double speed)
  {
    return {kinetic_energy, speed, {0.1, 0.2, 0.3}, FastestPoint::Kind::de, 42};
  }

  TEST (Watchdog, BalancedRunPasses)
  {
    Watchdog guard (0.05, 0.2, 0.);
    guard.set_initial (balanced);
    EXPECT_EQ (verdict (guard, balanced, de (0.9, 10.)), "");
  }

  TEST (Watchdog, NanIsNamed)
  {
    Watchdog guard (0.05, 0.2, 0.);
    guard.set_initial (balanced);
    const std::string m = verdict (guard, balanced, de (0.5, 1.), false);
    EXPECT_NE (m.find ("NaN or Inf"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Time step factor'"), std::string::npos) << m;
    EXPECT_NE (verdict (guard, balanced, de (std::numeric_limits<double>::quiet_NaN (), 1.)).find ("NaN"),
               std::string::npos);
  }

  TEST (Watchdog, EnergyGrowthBeyondTheToleranceIsStopped)
  {
    Watchdog guard (0.05, 0.2, 0.);
    guard.set_initial (balanced);
    // 4 % above the start passes, 6 % does not.
    EXPECT_EQ (verdict (guard, {1.04, 0., 0., 0.}, de (0.5, 1.)), "");
    const std::string m = verdict (guard, {1.06, 0., 0., 0.}, de (0.5, 1.));
    EXPECT_NE (m.find ("energy balance error"), std::string::npos) << m;
    EXPECT_NEAR (guard.worst_relative_error (), 0.06 / 1.06, 1e-12);
  }

  TEST (Watchdog, OnePointWithMoreThanTwiceTheEnergyReceivedIsStopped)
  {
    // The balance closes (the ledger's kinetic energy ½ m v_old·v_new of a mode that
    // flips sign each step stays small), but one DE holds 2.2 J of a 1 J budget.
    Watchdog guard (0.05, 0.2, 0.);
    guard.set_initial (balanced);
    EXPECT_EQ (verdict (guard, balanced, de (2.0, 40.)), "");
    const std::string m = verdict (guard, balanced, de (2.2, 42.));
    EXPECT_NE (m.find ("DE 42 at (0.1, 0.2, 0.3) m moves at 42 m/s"), std::string::npos) << m;
    EXPECT_NE (m.find ("more than twice all the energy the run has received"), std::string::npos) << m;
    EXPECT_NE (m.find ("c_stab"), std::string::npos) << m;
  }

  TEST (Watchdog, TheWorkOfTheLoadsRaisesTheBudget)
  {
    // 10 J of external work, all of it kinetic now: a DE with 5 J is fine.
    Watchdog guard (0.05, 0.2, 0.);
    guard.set_initial (balanced);
    EXPECT_EQ (verdict (guard, {11., 0., 0., 10.}, de (5., 100.)), "");
  }

  TEST (Watchdog, SpeedLimitIsNamed)
  {
    Watchdog guard (0.05, 0.2, 500.);
    guard.set_initial (balanced);
    EXPECT_EQ (verdict (guard, balanced, de (0.5, 499.)), "");
    const std::string m = verdict (guard, balanced, de (0.5, 501.));
    EXPECT_NE (m.find ("above the speed limit of 500 m/s"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Speed limit'"), std::string::npos) << m;
  }
} // namespace
