// The pieces of `spall study sweep`: result specifications and their reductions, the
// JSON reader, the Richardson estimate, the grid, scene settings and the SVG plot.
#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/io/json_reader.h>
#include <spall/io/svg_plot.h>
#include <spall/scene/scene.h>
#include <spall/study/richardson.h>
#include <spall/study/result_spec.h>
#include <spall/study/sweep_plan.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
  using namespace spall;

  /** The message of the InputError that @p f throws ("" if none). */
  template <typename F>
  std::string
  input_error (F f)
  {
    try
      {
        f ();
      }
    catch (const base::InputError &e)
      {
        return e.what ();
      }
    return "";
  }

  io::History
  linear_history ()
  {
    // u = 2 t - 1 over t in [0, 2] at uneven steps: its integral is exactly 2^2 - 2 = 2.
    io::History h;
    h.columns = {"time", "u"};
    for (const double t : {0., 0.5, 0.7, 1.6, 2.})
      h.rows.push_back ({t, 2. * t - 1.});
    return h;
  }
} // namespace

TEST (ResultSpec, ParsesLabelSignReductionAndFactor)
{
  const study::ResultSpec s = study::ResultSpec::parse ("peak stress = -min(dem: Wall 2 force z) * 7.0736e-4");
  EXPECT_EQ (s.label, "peak stress");
  EXPECT_EQ (s.argument, "dem: Wall 2 force z");
  EXPECT_EQ (s.reduction, study::ResultSpec::Reduction::min);
  EXPECT_DOUBLE_EQ (s.factor, -7.0736e-4);
  const study::ResultSpec units = study::ResultSpec::parse ("f (MPa) = absmax(u)");
  EXPECT_EQ (units.label, "f (MPa)");
  EXPECT_EQ (units.reduction, study::ResultSpec::Reduction::absmax);
  const study::ResultSpec plain = study::ResultSpec::parse ("summary(energy/balance error)");
  EXPECT_EQ (plain.label, "summary(energy/balance error)");
  EXPECT_FALSE (plain.needs_history ());
}

TEST (ResultSpec, RefusesWhatIsNotTheGrammar)
{
  for (const char *bad : {"max dem: u", "median(u)", "max()", "max(u) / 2", "max(u) * two"})
    EXPECT_NE (input_error ([&] { study::ResultSpec::parse (bad); }).find ("--result"), std::string::npos) << bad;
}

TEST (ResultSpec, ReductionsOfAHistoryColumnAreExact)
{
  const io::History h = linear_history ();
  const io::FlatJson none;
  auto value = [&] (const std::string &spec) { return study::ResultSpec::parse (spec).evaluate (none, h); };
  EXPECT_DOUBLE_EQ (value ("max(u)"), 3.);
  EXPECT_DOUBLE_EQ (value ("min(u)"), -1.);
  EXPECT_DOUBLE_EQ (value ("absmax(u)"), 3.);
  EXPECT_DOUBLE_EQ (value ("final(u)"), 3.);
  EXPECT_NEAR (value ("integral(u)"), 2., 1e-15); // the trapezoidal rule is exact on a line
  EXPECT_DOUBLE_EQ (value ("-max(u)*0.5"), -1.5);
  const std::string missing = input_error ([&] { value ("max(uu)"); });
  EXPECT_NE (missing.find ("no column 'uu'"), std::string::npos) << missing;
  EXPECT_NE (missing.find ("did you mean 'u'"), std::string::npos) << missing;
}

TEST (ResultSpec, SummaryValuesByTheirKeyPath)
{
  const io::FlatJson summary = io::parse_json ("{\"energy\": {\"balance error\": -2.5e-7}, \"steps\": 12}", "s");
  EXPECT_DOUBLE_EQ (study::ResultSpec::parse ("summary(energy/balance error)").evaluate (summary, {}), -2.5e-7);
  const std::string missing = input_error ([&] { study::ResultSpec::parse ("summary(step)").evaluate (summary, {}); });
  EXPECT_NE (missing.find ("did you mean 'steps'"), std::string::npos) << missing;
}

TEST (JsonReader, ReadsNestedObjectsArraysAndLiterals)
{
  const io::FlatJson j = io::parse_json (
    " { \"a\": {\"b\": 1.5e3, \"c\": \"x \\\"y\\\"\"}, \"list\": [1, {\"k\": true}, null], \"no\": false } ", "t");
  EXPECT_DOUBLE_EQ (j.numbers.at ("a/b"), 1500.);
  EXPECT_EQ (j.strings.at ("a/c"), "x \"y\"");
  EXPECT_DOUBLE_EQ (j.numbers.at ("list/0"), 1.);
  EXPECT_DOUBLE_EQ (j.numbers.at ("list/1/k"), 1.);
  EXPECT_TRUE (std::isnan (j.numbers.at ("list/2"))); // spall writes NaN as null
  EXPECT_DOUBLE_EQ (j.numbers.at ("no"), 0.);
  for (const char *bad : {"{\"a\": }", "{\"a\": 1", "{\"a\" 1}", "{} x", "\"open"})
    EXPECT_THROW (io::parse_json (bad, "t"), std::runtime_error) << bad;
}

TEST (Richardson, RecoversOrderAndLimitOfAPowerLaw)
{
  // f = 1 + 2 h^2 at halving steps, and f = 3 - h^1.5 at uneven ones: exact.
  const study::RichardsonEstimate square = study::richardson ({{0.4, 0.2, 0.1}}, {{1.32, 1.08, 1.02}});
  ASSERT_TRUE (square.valid);
  EXPECT_NEAR (square.order, 2., 1e-9);
  EXPECT_NEAR (square.extrapolated, 1., 1e-12);
  auto f = [] (double h) { return 3. - std::pow (h, 1.5); };
  const study::RichardsonEstimate uneven = study::richardson ({{0.3, 0.2, 0.05}}, {{f (0.3), f (0.2), f (0.05)}});
  ASSERT_TRUE (uneven.valid);
  EXPECT_NEAR (uneven.order, 1.5, 1e-9);
  EXPECT_NEAR (uneven.extrapolated, 3., 1e-12);
}

TEST (Richardson, RefusesSequencesThatDoNotConverge)
{
  EXPECT_FALSE (study::richardson ({{0.4, 0.2, 0.1}}, {{1., 2., 1.5}}).valid); // oscillates
  EXPECT_FALSE (study::richardson ({{0.1, 0.2, 0.4}}, {{1., 2., 3.}}).valid);  // steps grow
  // f = 1 + h^0.1: too slow to extrapolate from three runs.
  EXPECT_FALSE (study::richardson ({{0.4, 0.2, 0.1}}, {{1. + std::pow (0.4, 0.1), 1. + std::pow (0.2, 0.1),
                                                      1. + std::pow (0.1, 0.1)}})
                  .valid);
  const study::RichardsonEstimate converged = study::richardson ({{0.4, 0.2, 0.1}}, {{1.1, 1., 1.}});
  EXPECT_TRUE (converged.valid);
  EXPECT_DOUBLE_EQ (converged.extrapolated, 1.);
  // The finest two 1e-12 apart, the coarse two 0.1: converged faster than order 20.
  const study::RichardsonEstimate round_off = study::richardson ({{0.4, 0.2, 0.1}}, {{1.1, 1. + 1e-12, 1.}});
  EXPECT_TRUE (round_off.valid);
  EXPECT_DOUBLE_EQ (round_off.extrapolated, 1.);
}

TEST (SweepPlan, GridHasEveryCombinationLastParameterFastest)
{
  const std::vector<study::SweepParameter> p{study::SweepParameter::parse ("Simulation/Time step factor=0.4,0.2"),
                                             study::SweepParameter::parse ("DEM/Wall/Velocity=0, 0, -1;0, 0, -2;0,0,-3")};
  ASSERT_EQ (p[1].values.size (), 3U);
  EXPECT_EQ (p[1].values[0], "0, 0, -1");
  EXPECT_EQ (p[0].name (), "Time step factor");
  const std::vector<study::SweepPoint> grid = study::sweep_grid (p);
  ASSERT_EQ (grid.size (), 6U);
  EXPECT_EQ (grid[0].name, "run_001");
  EXPECT_EQ (grid[1].values, (std::vector<std::string>{"0.4", "0, 0, -2"}));
  EXPECT_EQ (grid[5].settings, (std::vector<std::string>{"Simulation/Time step factor=0.2", "DEM/Wall/Velocity=0,0,-3"}));
}

TEST (SweepPlan, CommandLineNeedsScenePathsResultsAndKnownReferences)
{
  const std::vector<std::string> good{"study", "sweep", "s.prm", "--output", "d", "--vary", "A/B=1,2",
                                      "--result", "x = max(u)", "--reference", "x=0.5", "--jobs", "3"};
  const study::SweepOptions o = study::SweepOptions::parse (good);
  EXPECT_EQ (o.jobs, 3U);
  EXPECT_EQ (o.references.at ("x"), "0.5");
  std::vector<std::string> unknown_label = good;
  unknown_label[10] = "y=0.5";
  EXPECT_NE (input_error ([&] { study::SweepOptions::parse (unknown_label); }).find ("no --result has the label 'y'"),
             std::string::npos);
  std::vector<std::string> no_vary (good.begin (), good.begin () + 5);
  EXPECT_NE (input_error ([&] { study::SweepOptions::parse (no_vary); }).find ("missing --vary"), std::string::npos);
  std::vector<std::string> twice = good;
  twice.insert (twice.begin () + 9, {"--result", "x = min(u)"});
  EXPECT_NE (input_error ([&] { study::SweepOptions::parse (twice); }).find ("two results have the label 'x'"),
             std::string::npos);
  EXPECT_NE (input_error ([&] { study::SweepParameter::parse ("A/B=1,2,"); }).find ("ends with a separator"),
             std::string::npos);
  std::vector<std::string> zero_jobs = good;
  zero_jobs[12] = "0";
  EXPECT_NE (input_error ([&] { study::SweepOptions::parse (zero_jobs); }).find ("--jobs '0'"), std::string::npos);
}

TEST (SceneSettings, OverrideTheFileAndNameThemselvesInErrors)
{
  const std::string scene = std::string (SPALL_SOURCE_DIR) + "/tests/verification/oscillator.prm";
  auto parsed_factor = [&] (const std::vector<std::string> &settings) {
    const scene::SceneFile file (scene, settings);
    dealii::ParameterHandler prm;
    scene::Scene::declare_parameters (prm, file.contents ());
    file.parse_into (prm);
    prm.enter_subsection ("Simulation");
    return prm.get_double ("Time step factor");
  };
  EXPECT_DOUBLE_EQ (parsed_factor ({}), 0.2);
  EXPECT_DOUBLE_EQ (parsed_factor ({"Simulation/Time step factor=0.05"}), 0.05);
  EXPECT_DOUBLE_EQ (parsed_factor ({"Simulation/Time step factor=0.05", "Simulation / Time step factor = 0.07"}), 0.07);
  const std::string misspelt = input_error ([&] { parsed_factor ({"Simulation/Time step facter=0.1"}); });
  EXPECT_EQ (misspelt.rfind ("--set 'Simulation/Time step facter=0.1'", 0), 0U) << misspelt;
  EXPECT_NE (misspelt.find ("Did you mean 'Time step factor'"), std::string::npos) << misspelt;
  EXPECT_NE (input_error ([&] { parsed_factor ({"Simulation/Time step factor=2e3"}); }).find ("does not match"),
             std::string::npos);
  EXPECT_NE (input_error ([&] { parsed_factor ({"no equal sign"}); }).find ("expected SUBSECTION"), std::string::npos);
  EXPECT_NE (input_error ([&] { parsed_factor ({"Simulation//x=1"}); }).find ("name is empty"), std::string::npos);
}

TEST (SceneSettings, TheIdentityOfASceneHoldsItsIncludedFiles)
{
  // A study reuses a run and a restart resumes one only if the scene is the same,
  // included files too: changing an included file changes source_text().
  const std::string dir = std::string (SPALL_UNIT_OUTPUT) + "/scene_identity";
  std::filesystem::create_directories (dir);
  std::ofstream (dir + "/part.prm") << "subsection Simulation\n  set End time = 1e-3\nend\n";
  std::ofstream (dir + "/scene.prm") << "include part.prm\n";
  const std::string before = scene::SceneFile (dir + "/scene.prm").source_text ();
  EXPECT_NE (before.find ("set End time = 1e-3"), std::string::npos);
  std::ofstream (dir + "/part.prm") << "subsection Simulation\n  set End time = 2e-3\nend\n";
  EXPECT_NE (scene::SceneFile (dir + "/scene.prm").source_text (), before);
}

TEST (SvgPlot, DrawsEveryDrawablePointAndTheReference)
{
  io::PlotPanel p;
  p.log_x = true;
  p.x = {1., 10., -1., 100.}; // -1 cannot be drawn on a log axis
  p.y = {3., 2., 1., std::nan ("")};
  p.reference = 2.5;
  p.reference_label = "ref <a&b>";
  const std::string svg = io::svg_figure ("t", {p, p});
  std::size_t circles = 0;
  for (std::size_t at = svg.find ("<circle"); at != std::string::npos; at = svg.find ("<circle", at + 1))
    ++circles;
  EXPECT_EQ (circles, 4U); // two drawable points per panel
  EXPECT_NE (svg.find ("ref &lt;a&amp;b&gt;"), std::string::npos);
  EXPECT_EQ (svg.find ("nan"), std::string::npos);
  EXPECT_EQ (svg.rfind ("</svg>"), svg.size () - 7);
}

TEST (SvgPlot, ValuesRoundOffApartStillGiveAFewTicks)
{
  io::PlotPanel p;
  p.x = {1., 2.};
  p.y = {3.5444, 3.5444 + 4e-16};
  const std::string svg = io::svg_figure ("t", {p});
  std::size_t lines = 0;
  for (std::size_t at = svg.find ("<line"); at != std::string::npos; at = svg.find ("<line", at + 1))
    ++lines;
  EXPECT_GE (lines, 2U);
  EXPECT_LE (lines, 60U);
}

TEST (SceneSettings, SubsectionsSwitchOffAndOn)
{
  const std::string dir = std::string (SPALL_UNIT_OUTPUT) + "/scene_switches";
  std::filesystem::create_directories (dir);
  std::ofstream (dir + "/scene.prm") << "subsection DEM\n  subsection Rolling resistance\n"
                                        "    set Plastic coefficient = 7\n  end\n  set Contacts = false\nend\n";
  auto has = [&] (const std::vector<std::string> &settings, const std::string &path) {
    return scene::SceneFile (dir + "/scene.prm", settings).contents ().has (path);
  };
  EXPECT_TRUE (has ({}, "DEM/Rolling resistance"));
  EXPECT_FALSE (has ({"DEM/Rolling resistance=off"}, "DEM/Rolling resistance"));
  EXPECT_FALSE (has ({}, "DEM/Strain rate effect"));
  EXPECT_TRUE (has ({"DEM/Strain rate effect=on"}, "DEM/Strain rate effect"));
  // What follows the switched-off block stays, at its line (error messages keep their lines).
  const scene::SceneFile off (dir + "/scene.prm", {"DEM/Rolling resistance=off"});
  dealii::ParameterHandler prm;
  scene::Scene::declare_parameters (prm, off.contents ());
  off.parse_into (prm);
  prm.enter_subsection ("DEM");
  EXPECT_FALSE (prm.get_bool ("Contacts"));
  EXPECT_EQ (std::count (off.source_text ().begin (), off.source_text ().end (), '\n'), 7); // 6 + the setting's comment
}
