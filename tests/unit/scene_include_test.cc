// `include FILE` in scene files: relative to the scene, top level only, not nested;
// each error names the file and the line.
#include <spall/base/exceptions.h>
#include <spall/scene/scene.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
  using namespace spall;

  const std::filesystem::path dir = std::filesystem::temp_directory_path () / "spall_scene_include";

  std::string
  write (const std::string &name, const std::string &text)
  {
    std::filesystem::create_directories ((dir / name).parent_path ());
    std::ofstream ((dir / name).string ()) << text;
    return (dir / name).string ();
  }

  std::string
  error_of (const std::string &path)
  {
    try
      {
        scene::SceneFile file (path);
      }
    catch (const base::InputError &e)
      {
        return e.what ();
      }
    return "";
  }

  const std::string calibration = "subsection Concrete\n  set Micro-macro alpha = 2.5\nend\n";

  TEST (SceneInclude, ReadsTheFileRelativeToTheScene)
  {
    write ("constants/calibration.prm", calibration);
    const std::string scene = write ("scene.prm", "# a scene\ninclude constants/calibration.prm   # alpha\n"
                                                  "subsection Concrete\n  set Density = 2000\nend\n");
    // From another working directory, so that a path relative to it would fail.
    const auto cwd = std::filesystem::current_path ();
    std::filesystem::current_path (std::filesystem::temp_directory_path ());
    scene::SceneFile file (scene);
    dealii::ParameterHandler prm;
    scene::Scene::declare_parameters (prm, file.contents ());
    file.parse_into (prm);
    std::filesystem::current_path (cwd);
    prm.enter_subsection ("Concrete");
    EXPECT_EQ (prm.get_double ("Micro-macro alpha"), 2.5);
    EXPECT_EQ (prm.get_double ("Density"), 2000.);
    prm.leave_subsection ();
    EXPECT_TRUE (file.contents ().has ("Concrete"));
  }

  TEST (SceneInclude, ErrorsNameTheFileAndTheLine)
  {
    std::string m = error_of (write ("missing.prm", "\n\ninclude nowhere.prm\n"));
    EXPECT_NE (m.find ("missing.prm, line 3"), std::string::npos) << m;
    EXPECT_NE (m.find ("nowhere.prm"), std::string::npos) << m;

    m = error_of (write ("inside.prm", "subsection Concrete\n  include calibration.prm\nend\n"));
    EXPECT_NE (m.find ("inside.prm, line 2"), std::string::npos) << m;
    EXPECT_NE (m.find ("top level"), std::string::npos) << m;

    write ("nested.prm", "include calibration.prm\n");
    write ("calibration.prm", calibration);
    m = error_of (write ("outer.prm", "include nested.prm\n"));
    EXPECT_NE (m.find ("must not include another"), std::string::npos) << m;

    m = error_of (write ("empty.prm", "include\n"));
    EXPECT_NE (m.find ("needs a file name"), std::string::npos) << m;
  }
} // namespace
