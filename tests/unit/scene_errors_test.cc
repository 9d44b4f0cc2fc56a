// Bad scene input is rejected with a message naming the file, the entry and what is allowed.
#include <spall/base/exceptions.h>
#include <spall/scene/scene.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  std::string
  error_of (const std::string &text)
  {
    // One folder per test: ctest runs the tests of this file side by side.
    const auto dir = std::filesystem::temp_directory_path () / "spall_scene_errors" /
                     ::testing::UnitTest::GetInstance ()->current_test_info ()->name ();
    std::filesystem::create_directories (dir);
    const std::string path = (dir / "bad.prm").string ();
    std::ofstream (path) << text;
    std::ostringstream log;
    try
      {
        spall::scene::SceneFile file (path);
        spall::scene::Scene scene (file, (dir / "out").string (), log);
      }
    catch (const spall::base::InputError &e)
      {
        return e.what ();
      }
    return "";
  }

  const std::string dem = "subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\nend\n";

  TEST (SceneErrors, UnknownEntryNamesFileAndEntry)
  {
    const std::string m = error_of ("subsection Simulation\n  set End tme = 1\nend\n" + dem);
    EXPECT_NE (m.find ("bad.prm"), std::string::npos) << m;
    EXPECT_NE (m.find ("End tme"), std::string::npos) << m;
  }

  TEST (SceneErrors, MisspeltNamesGetTheClosestValidOne)
  {
    std::string m = error_of ("subsection Simulation\n  set End tme = 1\nend\n" + dem);
    EXPECT_NE (m.find ("Did you mean 'End time' (in subsection 'Simulation')?"), std::string::npos) << m;
    m = error_of ("subsection DEM\n  subsection Cohesive law\n    set Tensile strenght = 3e6\n  end\n"
                  " subsection Packing\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("Did you mean 'Tensile strength' (in subsection 'DEM/Cohesive law')?"), std::string::npos)
      << m;
    m = error_of ("subsection Simulaton\n  set End time = 1\nend\n" + dem);
    EXPECT_NE (m.find ("Did you mean 'Simulation'?"), std::string::npos) << m;
    // Nothing close: no guess.
    m = error_of ("subsection Simulation\n  set Colour = 1\nend\n" + dem);
    EXPECT_NE (m.find ("Colour"), std::string::npos) << m;
    EXPECT_EQ (m.find ("Did you mean"), std::string::npos) << m;
  }

  TEST (SceneErrors, MisspeltNumberedSubsectionsGetTheNumberedName)
  {
    for (const std::string wrong : {"Wal 2", "Wall2"})
      {
        const std::string m = error_of ("subsection DEM\n subsection " + wrong + "\n end\n subsection Packing\n"
                                        "  set Radius = 0.1\n end\nend\n");
        EXPECT_NE (m.find ("bad.prm, line 2: there is no subsection '" + wrong + "' in 'DEM'."), std::string::npos) << m;
        EXPECT_NE (m.find ("Did you mean 'Wall 2' (in subsection 'DEM')?"), std::string::npos) << m;
      }
  }

  TEST (SceneErrors, ModulusInGigapascalsGetsTheUnit)
  {
    const std::string m = error_of ("subsection Concrete\n  set Young's modulus = 25\nend\n" + dem);
    EXPECT_NE (m.find ("bad.prm, line 2: entry 'Young's modulus' = 25: not in [Double 1000...1e+13"),
               std::string::npos) << m;
    EXPECT_NE (m.find ("Is it in GPa? The entry is in Pa: 25e9."), std::string::npos) << m;
  }

  TEST (SceneErrors, RepeatedSubsectionIsRefusedWithBothLines)
  {
    std::string m = error_of ("subsection Mesh\nend\nsubsection DEM\n subsection Wall\n end\n subsection Wall\n"
                              " end\n subsection Packing\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("bad.prm, line 6: subsection 'Wall' again in 'DEM' (first at line 4)"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Wall 2'"), std::string::npos) << m;
    m = error_of (dem + dem);
    EXPECT_NE (m.find ("bad.prm, line 6: subsection 'DEM' again (first at line 1)"), std::string::npos) << m;
  }

  TEST (SceneErrors, IncludesAndFilesThatAreNotFilesAreRefused)
  {
    std::string m = error_of ("include .\n" + dem);
    EXPECT_NE (m.find ("bad.prm, line 1: the included file '"), std::string::npos) << m;
    EXPECT_NE (m.find ("/.' is a directory"), std::string::npos) << m;
    m = error_of ("include /dev/zero\n" + dem);
    EXPECT_NE (m.find ("'/dev/zero' is not a regular file"), std::string::npos) << m;
    // Any text that is not a scene: named by file and line, its content not echoed.
    m = error_of ("include /etc/passwd\n" + dem);
    EXPECT_NE (m.find ("/etc/passwd, line 1: not a line of a parameter file"), std::string::npos) << m;
    EXPECT_EQ (m.find ("root"), std::string::npos) << m;
    m = error_of ("subsection DEM\n subsection Packing\n  set Type = file\n  set File = /dev/zero\n end\nend\n");
    EXPECT_NE (m.find ("the packing file '/dev/zero' is not a regular file"), std::string::npos) << m;
  }

  TEST (SceneErrors, WallWithEveryDeBehindItIsNamed)
  {
    // The DEs fill [0, 1]^3 (the default mesh); a plane at z = 1.5 whose normal points up.
    const std::string m =
      error_of ("subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\n subsection Wall 3\n"
                "  set Shape = plane\n  set Point = 0, 0, 1.5\n  set Normal = 0, 0, 1\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'DEM/Wall 3'"), std::string::npos) << m;
    EXPECT_NE (m.find ("every DE starts behind the wall"), std::string::npos) << m;
    // The same wall facing the DEs is accepted.
    EXPECT_EQ (error_of ("subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\n subsection Wall 3\n"
                         "  set Shape = plane\n  set Point = 0, 0, 1.5\n  set Normal = 0, 0, -1\n end\nend\n"),
               "");
  }

  TEST (SceneErrors, OutOfRangeValueNamesTheRange)
  {
    const std::string m = error_of ("subsection Concrete\n  set Poisson's ratio = 0.7\nend\n" + dem);
    EXPECT_NE (m.find ("bad.prm"), std::string::npos) << m;
    EXPECT_NE (m.find ("Poisson's ratio"), std::string::npos) << m;
    EXPECT_NE (m.find ("0.499"), std::string::npos) << m;
  }

  TEST (SceneErrors, MissingFilesAreNamed)
  {
    const std::string m = error_of ("subsection Mesh\n  set Shape = gmsh\n  set Gmsh file = nowhere.msh\nend\n" + dem);
    EXPECT_NE (m.find ("nowhere.msh"), std::string::npos) << m;
    EXPECT_NE (m.find ("Gmsh file"), std::string::npos) << m;
    std::ostringstream log;
    try
      {
        spall::scene::SceneFile file ("/nonexistent/scene.prm");
        FAIL ();
      }
    catch (const spall::base::InputError &e)
      {
        EXPECT_NE (std::string (e.what ()).find ("/nonexistent/scene.prm"), std::string::npos);
      }
  }

  TEST (SceneErrors, EmptyZoneAndBadRegion)
  {
    std::string m = error_of ("subsection DEM\n set Zone = box 5 5 5 6 6 6\n"
                              " subsection Packing\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("holds no DE"), std::string::npos) << m;
    m = error_of ("subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\n"
                  " subsection Point load\n  set Region = bx 0 0 0 1 1 1\n end\nend\n");
    EXPECT_NE (m.find ("DEM/Point load"), std::string::npos) << m;
    EXPECT_NE (m.find ("unknown region 'bx"), std::string::npos) << m;
  }

  TEST (SceneErrors, StrainGaugeNeedsTwoDistinctEnds)
  {
    const std::string probe = "subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\n subsection Probe\n";
    std::string m = error_of (probe + "  set Quantity = strain\n end\nend\n");
    EXPECT_NE (m.find ("entry 'Second region': a 'strain' gauge needs the region of its other end"), std::string::npos)
      << m;
    m = error_of (probe + "  set Second region = all\n end\nend\n");
    EXPECT_NE (m.find ("only a 'strain' gauge has a second region (Quantity is 'displacement')"), std::string::npos)
      << m;
    m = error_of (probe + "  set Quantity = strain\n  set Second region = all\n end\nend\n");
    EXPECT_NE (m.find ("the gauge's two regions have the same mean position"), std::string::npos) << m;
    m = error_of (probe + "  set Quantity = strain\n  set Second region = box 5 5 5 6 6 6\n end\nend\n");
    EXPECT_NE (m.find ("(entry 'Second region') holds no DE"), std::string::npos) << m;
  }

  TEST (SceneErrors, SceneWithoutPartIsRefused)
  {
    const std::string m = error_of ("subsection Simulation\n  set End time = 1\nend\n");
    EXPECT_NE (m.find ("no part"), std::string::npos) << m;
  }
} // namespace

namespace
{
  TEST (SceneErrors, AutoLambdaNeedsADensePacking)
  {
    const std::string m = error_of ("subsection DEM\n set Interaction coefficient = auto\n subsection Packing\n"
                                    "  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("bad.prm"), std::string::npos) << m;
    EXPECT_NE (m.find ("Interaction coefficient"), std::string::npos) << m;
    EXPECT_NE (m.find ("Type = dense"), std::string::npos) << m;
  }

  TEST (SceneErrors, LambdaOutOfRangeNamesTheRange)
  {
    const std::string m = error_of ("subsection DEM\n set Interaction coefficient = 0.5\n subsection Packing\n"
                                    "  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("Interaction coefficient"), std::string::npos) << m;
    EXPECT_NE (m.find ("neither 'auto' nor a number in [1.000000, 3.000000]"), std::string::npos) << m;
  }

  TEST (SceneErrors, DensePackingOfAMaterialZoneIsRefused)
  {
    const std::string m = error_of ("subsection DEM\n set Zone = material 1\n subsection Packing\n"
                                    "  set Type = dense\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("bad.prm, subsection 'DEM/Packing'"), std::string::npos) << m;
    EXPECT_NE (m.find ("'material' has none"), std::string::npos) << m;
  }
} // namespace

namespace
{
  TEST (SceneErrors, AutoLambdaInAZoneWithoutInteriorIsRefused)
  {
    // A slab 1 cm thick with R_max = 6 mm: no DE lies 3 R_max from the surface.
    const std::string m = error_of ("subsection Mesh\n set Upper corner = 0.1, 0.1, 0.01\nend\n"
                                    "subsection DEM\n set Interaction coefficient = auto\n subsection Packing\n"
                                    "  set Type = dense\n  set Radius = 0.004\n end\nend\n");
    EXPECT_NE (m.find ("Interaction coefficient"), std::string::npos) << m;
    EXPECT_NE (m.find ("interior DEs"), std::string::npos) << m;
  }
} // namespace

namespace
{
  // Values in the wrong unit pass every single range but not their combination.
  TEST (SceneErrors, YoungsModulusInMegapascalsIsCaught)
  {
    const std::string m = error_of ("subsection Concrete\n set Young's modulus = 30000\nend\n" + dem);
    EXPECT_NE (m.find ("bad.prm, subsection 'Concrete'"), std::string::npos) << m;
    EXPECT_NE (m.find ("wave speed sqrt(E / rho) of 3.53553 m/s"), std::string::npos) << m;
    EXPECT_NE (m.find ("100 to 20000 m/s"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Check physical ranges = false'"), std::string::npos) << m;
  }

  TEST (SceneErrors, DensityInGramsPerCubicCentimetreIsCaught)
  {
    const std::string m = error_of ("subsection Mesh\n set Subdivisions = 2, 1, 1\nend\n"
                                    "subsection Solid\n set Density = 2.4\nend\n");
    EXPECT_NE (m.find ("subsection 'Solid'"), std::string::npos) << m;
    EXPECT_NE (m.find ("111803"), std::string::npos) << m;
  }

  TEST (SceneErrors, StrengthInMegapascalsIsCaught)
  {
    const std::string m = error_of ("subsection DEM\n subsection Cohesive law\n  set Tensile strength = 3\n end\n"
                                    " subsection Packing\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'DEM/Cohesive law': 'Tensile strength' = 3 Pa is 1e-10"), std::string::npos) << m;
    EXPECT_NE (m.find ("1e-06 to 0.1"), std::string::npos) << m;
  }

  TEST (SceneErrors, TheUnitCheckCanBeTurnedOff)
  {
    const std::string m = error_of ("subsection Simulation\n set Check physical ranges = false\nend\n"
                                    "subsection Concrete\n set Young's modulus = 30000\nend\n" + dem);
    EXPECT_EQ (m, "");
  }

  TEST (SceneErrors, PackingLargerThanItsRegionIsRefused)
  {
    const std::string m = error_of ("subsection DEM\n set Zone = box 0 0 0 1 1 0.05\n"
                                    " subsection Packing\n  set Radius = 0.1\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'DEM/Packing', entry 'Radius'"), std::string::npos) << m;
    EXPECT_NE (m.find ("narrowest width in the mesh is 0.05"), std::string::npos) << m;
  }

  // deal.II checks no pattern for a value holding '{' (a variant list of a parameter
  // study): found by the fuzz test as an internal error at the first read.
  TEST (SceneErrors, AValueWithABraceIsRefused)
  {
    const std::string m = error_of ("subsection Concrete\n set Poisson's ratio = 0.2{\nend\n" + dem);
    EXPECT_NE (m.find ("line 2: 'set Poisson's ratio = 0.2{': a value cannot hold '{'"), std::string::npos) << m;
  }

  TEST (SceneErrors, TimeStepFactorAboveOneIsRefused)
  {
    const std::string m = error_of ("subsection Simulation\n set Time step factor = 1.5\nend\n" + dem);
    EXPECT_NE (m.find ("'Time step factor'"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Allow unstable time step = true'"), std::string::npos) << m;
  }
} // namespace

namespace
{
  // A typo that asks for far more than the machine holds is refused before anything is built.
  TEST (SceneErrors, MeshBeyondTheMemoryLimitIsRefused)
  {
    const std::string m = error_of ("subsection Mesh\n set Subdivisions = 10000, 10000, 10000\nend\n" + dem);
    EXPECT_NE (m.find ("1000000000000 cells refined 0 times"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Memory limit'"), std::string::npos) << m;
  }

  TEST (SceneErrors, PackingBeyondTheMemoryLimitIsRefused)
  {
    const std::string m = error_of ("subsection Simulation\n set Memory limit = 1e9\nend\n"
                                    "subsection DEM\n subsection Packing\n  set Radius = 0.0005\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'DEM/Packing', entry 'Radius'"), std::string::npos) << m;
    // 0.64 / (4/3 pi 0.0005^3) in 1 m^3.
    EXPECT_NE (m.find ("about 1.22231e+09 DEs"), std::string::npos) << m;
    EXPECT_NE (m.find ("500000 DEs"), std::string::npos) << m;
  }
} // namespace

namespace
{
  // A bar 1 m long, 2 elements, with a block of FE around its start.
  const std::string welded = "subsection Mesh\n set Lower corner = -0.1, -0.1, -0.1\n set Upper corner = 0, 0.1, 0.1\nend\n"
                             "subsection Solid\nend\n"
                             "subsection Bars\n subsection Steel\n end\n subsection Bar\n  set From = -0.05, 0, 0\n"
                             "  set To = 1, 0, 0\n"
                             "  set Elements = 2\n  set Diameter = 0.02\n  set End = clamped\n end\nend\n";

  TEST (SceneErrors, TieNeedsASolidANodeInsideItAndAFreeNode)
  {
    std::string m = error_of ("subsection Bars\n subsection Steel\n end\n subsection Bar\n  set To = 1, 0, 0\n end\nend\n"
                              "subsection Tie\n set Bar nodes = all\nend\n");
    EXPECT_NE (m.find ("subsection 'Tie'"), std::string::npos) << m;
    EXPECT_NE (m.find ("'Solid' and 'Bars'"), std::string::npos) << m;
    m = error_of (welded + "subsection Tie\n set Bar nodes = box 0.9 -1 -1 2 1 1\nend\n");
    EXPECT_NE (m.find ("bad.prm, subsection 'Tie'"), std::string::npos) << m;
    EXPECT_NE (m.find ("already held"), std::string::npos) << m;
    m = error_of (welded + "subsection Tie\n set Bar nodes = box 0.4 -1 -1 0.6 1 1\nend\n");
    EXPECT_NE (m.find ("outside the solid"), std::string::npos) << m;
    EXPECT_NE (m.find ("Bar nodes"), std::string::npos) << m;
    m = error_of (welded + "subsection Tie 2\n set Bar nodes = box 3 3 3 4 4 4\nend\n");
    EXPECT_NE (m.find ("subsection 'Tie 2'"), std::string::npos) << m;
    EXPECT_NE (m.find ("holds no bar node"), std::string::npos) << m;
  }
} // namespace

namespace
{
  /** A small coupled bar ([coupling]): DEs in x < 0.4 of a 0.8 m bar, a solid over it, @p coupling and @p dem_extra. */
  std::string
  coupled_scene (const std::string &coupling, const std::string &zone = "box -1 -1 -1 0.4 1 1",
                 const std::string &dem_extra = "")
  {
    return "subsection Mesh\n set Upper corner = 0.8, 0.2, 0.2\n set Subdivisions = 8, 2, 2\nend\n"
           "subsection DEM\n set Zone = " +
           zone + "\n" + dem_extra + " subsection Packing\n  set Type = simple cubic\n  set Radius = 0.025\n end\nend\n" +
           "subsection Solid\nend\nsubsection Coupling\n" + coupling + "end\n";
  }

  TEST (SceneErrors, CouplingBandNarrowerThanTwoDiameters)
  {
    const std::string m = error_of (coupled_scene (" set Band width = 1.5 diameters\n"));
    EXPECT_NE (m.find ("subsection 'Coupling', entry 'Band width'"), std::string::npos) << m;
    EXPECT_NE (m.find ("narrower than 2 mean DE diameters"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingBandWidthIsALength)
  {
    const std::string m = error_of (coupled_scene (" set Band width = wide\n"));
    EXPECT_NE (m.find ("entry 'Band width': 'wide' is not a positive length"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingZoneNeedsASurface)
  {
    const std::string m = error_of (coupled_scene ("", "all"));
    EXPECT_NE (m.find ("subsection 'Coupling'"), std::string::npos) << m;
    EXPECT_NE (m.find ("no closed-form surface"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingRefusesImposedMotionInTheBand)
  {
    const std::string m = error_of (coupled_scene (
      "", "box -1 -1 -1 0.4 1 1",
      " subsection Imposed velocity\n  set Region = box 0.3 -1 -1 1 1 1\n  set Velocity = 1, 0, 0\n end\n"));
    EXPECT_NE (m.find ("has an imposed motion and lies in the coupling band"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingBreakageThresholdsInOrder)
  {
    const std::string m =
      error_of (coupled_scene (" set Band breakage warning = 0.2\n set Band breakage stop = 0.1\n"));
    EXPECT_NE (m.find ("'Band breakage warning' (0.2) must not exceed 'Band breakage stop' (0.1)"), std::string::npos)
      << m;
  }

  TEST (SceneErrors, CouplingRefusesSolidLoadsInTheDemCore)
  {
    std::string text = coupled_scene ("");
    text.replace (text.find ("subsection Solid\nend\n"), std::string ("subsection Solid\nend\n").size (),
                  "subsection Solid\n subsection Surface load\n  set Region = box -1 -1 -1 1e-6 1 1\n"
                  "  set Pressure = 1e6\n end\nend\n");
    const std::string m = error_of (text);
    EXPECT_NE (m.find ("subsection 'Solid/Surface load'"), std::string::npos) << m;
    EXPECT_NE (m.find ("in the DEM core, where the solid has no stiffness"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingRefusesATieInTheDemZone)
  {
    // Bar nodes welded where the solid holds a share of the body (the band) or none (the
    // core): the bond carries the bar there.
    const std::string m = error_of (coupled_scene ("") +
                                    "subsection Bars\n subsection Steel\n  set Yield stress = 500e6\n end\n subsection Bar\n  set From = 0.1, 0.1, 0.1\n"
                                    "  set To = 0.7, 0.1, 0.1\n  set Elements = 6\n end\nend\n"
                                    "subsection Tie\n set Bar nodes = box 0.25 -1 -1 1 1 1\nend\n");
    EXPECT_NE (m.find ("subsection 'Tie', entry 'Bar nodes'"), std::string::npos) << m;
    EXPECT_NE (m.find ("lies in the DEM zone of the coupling"), std::string::npos) << m;
  }

  TEST (SceneErrors, SolidImposedVelocityComponentsAreXYZ)
  {
    const std::string solid = "subsection Solid\n subsection Imposed velocity\n  set Region = box -1 -1 -1 0.1 1 1\n"
                              "  set Components = ";
    std::string m = error_of (solid + "z, w\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'Solid/Imposed velocity', entry 'Components': 'w' is not x, y or z"),
               std::string::npos)
      << m;
    m = error_of (solid + "none\n end\nend\n");
    EXPECT_NE (m.find ("'none' imposes nothing"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingRefusesABandNarrowerThanItsCells)
  {
    std::string text = coupled_scene ("");
    text.replace (text.find ("Subdivisions = 8, 2, 2"), std::string ("Subdivisions = 8, 2, 2").size (),
                  "Subdivisions = 2, 1, 1");
    const std::string m = error_of (text);
    EXPECT_NE (m.find ("subsection 'Coupling', entry 'Band width': the band's FE cells are up to 0.4 m"),
               std::string::npos)
      << m;
    EXPECT_NE (m.find ("a band narrower than one cell"), std::string::npos) << m;
  }

  TEST (SceneErrors, CouplingNeedsDemAndSolid)
  {
    const std::string m = error_of ("subsection DEM\n subsection Packing\n  set Radius = 0.1\n end\nend\n"
                                    "subsection Coupling\nend\n");
    EXPECT_NE (m.find ("Coupling"), std::string::npos) << m;
    EXPECT_NE (m.find ("Solid"), std::string::npos) << m;
  }

  TEST (SceneErrors, BadRigidBodiesAreRefusedNamingTheEntry)
  {
    std::string m = error_of (dem + "subsection Rigid body 2\n set Shape = cylinder\n set Radius = 0.05\n"
                                    " set Length = 0.04\n set Nose = hemispherical\nend\n");
    EXPECT_NE (m.find ("subsection 'Rigid body 2', entry 'Length': the cylinder must be longer than its nose (0.05 m"),
               std::string::npos)
      << m;
    m = error_of (dem + "subsection Rigid body\n set Principal moments = 1, 1, 3\nend\n");
    EXPECT_NE (m.find ("entry 'Principal moments': each must be > 0 and at most the sum of the other two"),
               std::string::npos)
      << m;
    m = error_of (dem + "subsection Rigid body\n set Imposed components = x, q\nend\n");
    EXPECT_NE (m.find ("entry 'Imposed components': 'q' is not x, y or z"), std::string::npos) << m;
  }

  TEST (SceneErrors, ContactsNameTwoPartsOfTheScene)
  {
    std::string m = error_of (dem + "subsection Rigid body\nend\nsubsection Contact 3\n set Parts = DEM, Rigid body 4\nend\n");
    EXPECT_NE (m.find ("subsection 'Contact 3', entry 'Parts': 'Rigid body 4' is not a part of the scene"),
               std::string::npos)
      << m;
    m = error_of (dem + "subsection Rigid body\nend\nsubsection Contact\n set Parts = DEM\nend\n");
    EXPECT_NE (m.find ("entry 'Parts': name two parts"), std::string::npos) << m;
    m = error_of (dem + "subsection Rigid body\n set Shape = box\nend\nsubsection Rigid body 2\n set Shape = cylinder\nend\n"
                        "subsection Contact\n set Parts = Rigid body, Rigid body 2\nend\n");
    EXPECT_NE (m.find ("entry 'Parts': contact between two rigid bodies is built with one of them a sphere (Hertz); "
                       "'Rigid body' and 'Rigid body 2' are a box of sides"), std::string::npos) << m;
    m = error_of (dem + "subsection Rigid body\nend\nsubsection Contact\n set Parts = Rigid body, Rigid body\nend\n");
    EXPECT_NE (m.find ("entry 'Parts': 'Rigid body' twice; name two parts"), std::string::npos) << m;
  }

  TEST (SceneErrors, AMeshBodyNeedsItsFile)
  {
    std::string m = error_of (dem + "subsection Rigid body\n set Shape = mesh\nend\n");
    EXPECT_NE (m.find ("subsection 'Rigid body', entry 'Mesh file': 'Shape = mesh' needs the gmsh file"),
               std::string::npos) << m;
    m = error_of (dem + "subsection Rigid body\n set Shape = mesh\n set Mesh file = no_such.msh\nend\n");
    EXPECT_NE (m.find ("entry 'Mesh file': cannot open the mesh file"), std::string::npos) << m;
    EXPECT_NE (m.find ("no_such.msh"), std::string::npos) << m;
  }

  TEST (SceneErrors, SolidRegionFollowsTheCellsAndHoldsOne)
  {
    const std::string mesh = "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n";
    std::string m = error_of (mesh + dem + "subsection Solid\n set Region = box -1 -1 -1 2 2 0.3\nend\n");
    EXPECT_NE (m.find ("subsection 'Solid', entry 'Region': region 'box -1 -1 -1 2 2 0.3' cuts the cell of centre "
                       "(0.25, 0.25, 0.25): the solid fills whole cells"), std::string::npos) << m;
    m = error_of (mesh + dem + "subsection Solid\n set Region = sphere 0.5 0.5 0.5 0.1\nend\n");
    EXPECT_NE (m.find ("entry 'Region': region 'sphere 0.5 0.5 0.5 0.1' holds the centre of no cell"), std::string::npos)
      << m;
    // A bar welded where the solid is void.
    m = error_of (mesh + dem + "subsection Solid\n set Region = box -1 -1 -1 2 2 0.5\nend\n"
                  "subsection Bars\n subsection Steel\n  set Yield stress = 500e6\n end\n subsection Bar\n"
                  "  set From = 0.1, 0.5, 0.75\n  set To = 0.9, 0.5, 0.75\n  set Elements = 4\n end\nend\n"
                  "subsection Tie\n set Bar nodes = all\nend\n");
    EXPECT_NE (m.find ("subsection 'Tie', entry 'Bar nodes': the bar node at"), std::string::npos) << m;
    EXPECT_NE (m.find ("lies where the solid has no stiffness (a void cell outside 'Solid/Region'"), std::string::npos) << m;
  }

  TEST (SceneErrors, DesTouchTheSolidOnceAndNotThroughACoupling)
  {
    const std::string pair = "subsection Contact\n set Parts = DEM, Solid\nend\n";
    std::string m = error_of (dem + "subsection Solid\nend\n" + pair + "subsection Contact 2\n set Parts = Solid, DEM\nend\n");
    EXPECT_NE (m.find ("subsection 'Contact 2', entry 'Parts': the DEs and the solid's faces are in contact already "
                       "("), std::string::npos) << m;
    m = error_of (coupled_scene ("") + pair);
    EXPECT_NE (m.find ("the 'Coupling' ties the DEs to the solid already"), std::string::npos) << m;
  }
} // namespace

namespace
{
  /** A gmsh 2.2 file of quadrilaterals beside the test's scene: @p nodes "x y z" lines, @p quads "a b c d" lines. */
  std::string
  quad_mesh (const std::string &name, const std::vector<std::string> &nodes, const std::vector<std::string> &quads)
  {
    const auto dir = std::filesystem::temp_directory_path () / "spall_scene_errors" /
                     ::testing::UnitTest::GetInstance ()->current_test_info ()->name ();
    std::filesystem::create_directories (dir);
    const std::string path = (dir / name).string ();
    std::ofstream out (path);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << nodes.size () << "\n";
    for (std::size_t n = 0; n < nodes.size (); ++n)
      out << n + 1 << " " << nodes[n] << "\n";
    out << "$EndNodes\n$Elements\n" << quads.size () << "\n";
    for (std::size_t q = 0; q < quads.size (); ++q)
      out << q + 1 << " 3 2 1 1 " << quads[q] << "\n";
    out << "$EndElements\n";
    return path;
  }

  std::string
  shell_piece (const std::string &entries)
  {
    return "subsection Shell\n subsection Piece\n" + entries + " end\nend\n";
  }

  TEST (SceneErrors, ShellPiecesAreRefusedWithTheEntryToChange)
  {
    std::string m = error_of ("subsection Shell\nend\n");
    EXPECT_NE (m.find ("subsection 'Shell': a shell needs at least one subsection 'Piece'"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Subdivisions = 16, 16\n  set Thickness = 0.1\n"));
    EXPECT_NE (m.find ("subsection 'Shell/Piece', entry 'Thickness': 0.1 m is more than the shortest edge of the "
                       "cell of centre"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Edge 2 = 2, 0, 0\n"));
    EXPECT_NE (m.find ("entries 'Edge 1' and 'Edge 2': they must span a plane"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Geometry = cylinder\n  set Angle from = 30\n  set Angle to = 20\n"));
    EXPECT_NE (m.find ("entries 'Angle from' and 'Angle to': 'Angle to' must exceed 'Angle from'"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Geometry = cylinder\n  set Angle zero direction = 0, 0, 2\n"));
    EXPECT_NE (m.find ("entry 'Angle zero direction': it must not be parallel to the axis"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Geometry = mesh\n"));
    EXPECT_NE (m.find ("entry 'Mesh file': 'Geometry = mesh' needs a gmsh file"), std::string::npos) << m;
  }

  TEST (SceneErrors, ShellMeshesMustBeOrientedAndFlat)
  {
    const std::vector<std::string> square = {"0 0 0", "1 0 0", "1 1 0", "0 1 0", "2 0 0", "2 1 0"};
    // The second cell runs along the shared edge (2-3) in the direction of the first.
    std::string m = error_of (shell_piece ("  set Geometry = mesh\n  set Thickness = 0.01\n  set Mesh file = " +
                                           quad_mesh ("flipped.msh", square, {"1 2 3 4", "2 3 6 5"}) + "\n"));
    EXPECT_NE (m.find ("and its neighbour run along their shared edge in the same direction: their normals are opposite"),
               std::string::npos) << m;
    const std::vector<std::string> warped = {"0 0 0", "1 0 0", "1 1 0.3", "0 1 0"};
    m = error_of (shell_piece ("  set Geometry = mesh\n  set Thickness = 0.01\n  set Mesh file = " +
                               quad_mesh ("warped.msh", warped, {"1 2 3 4"}) + "\n"));
    EXPECT_NE (m.find ("is warped by 0.0513 (corners' distance from their mean plane over the mean diagonal), above "
                       "'Warping limit' = 0.05"), std::string::npos) << m;
  }

  TEST (SceneErrors, ShellSupportsNameTheirComponentsAndNodes)
  {
    const std::string piece = " subsection Piece\n  set Thickness = 0.01\n end\n";
    std::string m = error_of ("subsection Shell\n" + piece + " subsection Imposed velocity\n  set Components = x, w\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'Shell/Imposed velocity', entry 'Components': 'w' is not a shell component (allowed: "
                       "'none' or a list of x, y, z, rx, ry, rz)"), std::string::npos) << m;
    m = error_of ("subsection Shell\n" + piece + " subsection Point load\n  set Region = sphere 5 5 5 0.1\n end\nend\n");
    EXPECT_NE (m.find ("subsection 'Shell/Point load', entry 'Region': region 'sphere 5 5 5 0.1' holds no node of the shell"),
               std::string::npos) << m;
    m = error_of ("subsection Shell\n" + piece + " subsection Imposed velocity\n  set Region = box -1 -1 -1 0.6 2 1\n end\n"
                  " subsection Imposed velocity 2\n  set Region = box 0.4 -1 -1 2 2 1\n end\nend\n");
    EXPECT_NE (m.find ("a node is already driven by another imposed velocity"), std::string::npos) << m;
  }

  TEST (SceneErrors, ShellContactsNamePairsThatAreBuilt)
  {
    const std::string shell = "subsection Shell\n subsection Piece\n  set Thickness = 0.01\n end\nend\n";
    std::string m = error_of (shell + "subsection Contact\n set Parts = Shell, Shell\nend\nsubsection Contact 2\n"
                              " set Parts = Shell, Shell\nend\n");
    EXPECT_NE (m.find ("subsection 'Contact 2', entry 'Parts': the shell's self-contact is set already ("),
               std::string::npos) << m;
    m = error_of (dem + shell + "subsection Contact\n set Parts = DEM, Shell\nend\nsubsection Contact 2\n"
                  " set Parts = Shell, DEM\nend\n");
    EXPECT_NE (m.find ("subsection 'Contact 2', entry 'Parts': the DEs and the shell are in contact already ("),
               std::string::npos) << m;
    m = error_of (dem + shell + "subsection Solid\nend\nsubsection Contact\n set Parts = Solid, Shell\nend\n");
    EXPECT_NE (m.find ("entry 'Parts': contact between 'Solid' and 'Shell' is not built yet"), std::string::npos) << m;
    m = error_of ("subsection Contact\n set Parts = Shell, DEM\nend\n" + dem);
    EXPECT_NE (m.find ("entry 'Parts': 'Shell' is not a part of the scene (a contact names 'DEM', 'Solid', 'Shell'"),
               std::string::npos) << m;
  }
} // namespace

namespace
{
  TEST (SceneErrors, ShellSteelNamesItsPlasticityEntries)
  {
    std::string m = error_of (shell_piece ("  set Young's modulus = 1e8\n  set Yield stress = 2e8\n"));
    EXPECT_NE (m.find ("subsection 'Shell/Piece', entry 'Yield stress': 2e+08 Pa is not below 'Young's modulus' "
                       "(1e+08 Pa)"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Yield stress = 250e6\n  set Hardening modulus = 300e9\n"));
    EXPECT_NE (m.find ("entry 'Hardening modulus': 3e+11 Pa is not below 'Young's modulus'"), std::string::npos) << m;
    m = error_of (shell_piece ("  set Cowper-Symonds D = 40.4\n"));
    EXPECT_NE (m.find ("entries 'Hardening modulus' and 'Cowper-Symonds D': they shape a plastic steel; set its "
                       "'Yield stress' too"), std::string::npos) << m;
  }
} // namespace
