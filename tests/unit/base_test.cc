// Time functions and the subsection scan of scene files.
#include <spall/base/exact_sum.h>
#include <spall/base/exceptions.h>
#include <spall/base/scene_contents.h>
#include <spall/base/text.h>
#include <spall/base/time_function.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
  using spall::base::exact_text;
  using spall::base::TimeFunction;

  TEST (TimeFunction, IntegralIsExact)
  {
    EXPECT_DOUBLE_EQ (TimeFunction::parse ("constant", "x").integral (2.), 2.);
    const TimeFunction step = TimeFunction::parse ("step 1", "x");
    EXPECT_DOUBLE_EQ (step.integral (0.5), 0.);
    EXPECT_DOUBLE_EQ (step.integral (3.), 2.);
    const TimeFunction ramp = TimeFunction::parse ("table 0:0, 1:1", "x");
    EXPECT_DOUBLE_EQ (ramp.integral (0.5), 0.125);
    EXPECT_DOUBLE_EQ (ramp.integral (3.), 2.5);
    // Constant 2 before its first point at t = 1, then up to 4 at t = 2.
    const TimeFunction late = TimeFunction::parse ("table 1:2, 2:4", "x");
    EXPECT_DOUBLE_EQ (late.integral (0.5), 1.);
    EXPECT_DOUBLE_EQ (late.integral (2.), 5.);
    EXPECT_DOUBLE_EQ (late.integral (3.), 9.);
  }

  TEST (TimeFunction, ConstantStepAndTable)
  {
    EXPECT_EQ (TimeFunction::parse ("constant", "x").value (-1.), 1.);
    const TimeFunction step = TimeFunction::parse ("step 2e-3", "x");
    EXPECT_EQ (step.value (1.9e-3), 0.);
    EXPECT_EQ (step.value (2e-3), 1.);
    const TimeFunction table = TimeFunction::parse ("table 0:0, 1e-3:2, 3e-3:-2", "x");
    EXPECT_EQ (table.value (-1.), 0.);
    EXPECT_DOUBLE_EQ (table.value (0.5e-3), 1.);
    EXPECT_DOUBLE_EQ (table.value (2e-3), 0.);
    EXPECT_EQ (table.value (1.), -2.);
  }

  TEST (TimeFunction, MalformedTextNamesTheEntry)
  {
    for (const char *bad : {"ramp", "table 0:0, 1e-3", "table 1:0, 0.5:1", "step abc", "table"})
      try
        {
          TimeFunction::parse (bad, "scene.prm, entry 'Time function'");
          FAIL () << bad << " was accepted";
        }
      catch (const spall::base::InputError &e)
        {
          EXPECT_NE (std::string (e.what ()).find ("scene.prm, entry 'Time function'"), std::string::npos);
        }
  }

  TEST (SceneContents, FindsNestedAndNumberedSubsections)
  {
    const auto c = spall::base::SceneContents::scan ("subsection DEM  # comment\n"
                                                     "  subsection Point load\n  end\n"
                                                     "  subsection   Point load 2\n  end\n"
                                                     "  subsection Point loads\n  end\n"
                                                     "end\nsubsection Output\nend\n");
    EXPECT_TRUE (c.has ("DEM"));
    EXPECT_TRUE (c.has ("DEM/Point load 2"));
    EXPECT_TRUE (c.has ("Output"));
    EXPECT_FALSE (c.has ("Point load"));
    const auto loads = c.instances ("DEM", "Point load");
    ASSERT_EQ (loads.size (), 2u);
    EXPECT_EQ (loads[1], "Point load 2");
  }
} // namespace

namespace
{
  // The sums the state depends on across ranks ([mpi]): the same bits in any order and
  // any split of the terms, and within 2^-60 per term of the exact sum.
  TEST (ExactText, ShortestFormThatReadsBackTheSameDouble)
  {
    EXPECT_EQ (exact_text (1e-6), "1e-06");
    EXPECT_EQ (exact_text (0.05), "0.05");
    EXPECT_EQ (exact_text (0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ (exact_text (210e9), "2.1e+11");
    EXPECT_EQ (exact_text (0.), "0");
    // Random doubles of every magnitude, subnormals included, read back bit for bit.
    std::mt19937_64 random (5);
    std::uniform_real_distribution<double> mantissa (1., 2.);
    std::uniform_int_distribution<int> exponent (-1070, 1000);
    for (int k = 0; k < 20000; ++k)
      {
        const double x = std::ldexp (mantissa (random), exponent (random)) * (k % 2 ? -1. : 1.);
        const std::string text = exact_text (x);
        EXPECT_EQ (std::strtod (text.c_str (), nullptr), x) << text;
        EXPECT_LE (text.size (), 24u);
      }
  }

  TEST (ExactSum, SameBitsInAnyOrderAndSplit)
  {
    std::mt19937_64 random (11);
    std::uniform_real_distribution<double> mantissa (-1., 1.);
    std::uniform_int_distribution<int> exponent (-40, 30);
    std::vector<double> terms (1000);
    long double reference = 0.;
    for (double &t : terms)
      {
        t = std::ldexp (mantissa (random), exponent (random));
        reference += t;
      }
    spall::base::ExactSum forward, split_a, split_b;
    for (const double t : terms)
      forward.add (t);
    std::shuffle (terms.begin (), terms.end (), random);
    for (std::size_t k = 0; k < terms.size (); ++k)
      (k % 3 == 0 ? split_a : split_b).add (terms[k]);
    split_b += split_a;
    EXPECT_EQ (forward.value (), split_b.value ());
    // Terms up to 2^30 (1e9): the long double reference holds their sum to about 1e-6.
    EXPECT_NEAR (forward.value (), static_cast<double> (reference), 1e-5);
  }

  // The conversion of a scaled term to integer units gives what libgcc's does, bit
  // for bit, over the whole range of terms (|term| from 2^-70 to 2^66).
  TEST (ExactSum, UnitsAreThoseOfTheCompilersConversion)
  {
    std::mt19937_64 random (12);
    std::uniform_real_distribution<double> mantissa (1., 2.);
    std::uniform_int_distribution<int> exponent (-10, 126);
    for (int k = 0; k < 200000; ++k)
      {
        const double v = std::ldexp (mantissa (random), exponent (random)) * (k % 2 ? -1. : 1.);
        const __int128 expected = static_cast<__int128> (v);
        const __int128 units = spall::base::ExactSum::units_of (v);
        ASSERT_TRUE (units == expected) << "v = " << v;
      }
    for (const double edge : {0x1p63, -0x1p63, 0x1p63 - 1024., -(0x1p63 - 1024.), 0x1p64, 0x1p126 * 1.9999, 0.5, -0.5, 0.})
      EXPECT_TRUE (spall::base::ExactSum::units_of (edge) == static_cast<__int128> (edge)) << edge;
  }
} // namespace
