// Fuzzing the scene reader ([robust]): thousands of random edits of the shipped scenes
// (lines deleted, doubled, swapped or cut; values, numbers and names changed; subsection
// ends lost; garbage inserted; blocks repeated; includes and files that are directories,
// devices or any text, [ux]) are read and built as `spall check` does. Each must build
// or be refused with base::InputError, the error that reaches the user as a message
// naming the file and the entry: any other exception, a crash or a hang is a defect.
#include <spall/base/exceptions.h>
#include <spall/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  namespace fs = std::filesystem;

  const fs::path output = fs::path (SPALL_UNIT_OUTPUT) / "fuzz";

  std::vector<std::string>
  lines_of (const std::string &text)
  {
    std::vector<std::string> lines;
    std::istringstream in (text);
    for (std::string line; std::getline (in, line);)
      lines.push_back (line);
    return lines;
  }

  std::string
  text_of (const std::vector<std::string> &lines)
  {
    std::string text;
    for (const std::string &line : lines)
      text += line + "\n";
    return text;
  }

  /** Random edits of scene texts, reproducible from the seed. */
  class Mutator
  {
  public:
    explicit Mutator (const std::uint64_t seed) : random (seed) {}

    std::string
    mutate (const std::string &text)
    {
      std::string result = text;
      const int edits = 1 + pick (3);
      for (int e = 0; e < edits; ++e)
        result = edit (result);
      return result;
    }

  private:
    std::size_t pick (const std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t> (0, n - 1) (random); }

    std::string
    edit (const std::string &text)
    {
      std::vector<std::string> lines = lines_of (text);
      if (lines.empty ())
        return "set = \n";
      const std::size_t l = pick (lines.size ());
      // Cases 0 to 8 and the default as many times as each of the three [ux] edits.
      const std::size_t kind = pick (11);
      switch (kind == 10 ? 9 + pick (3) : (kind == 9 ? 12 : kind))
        {
          case 0:
            lines.erase (lines.begin () + static_cast<long> (l));
            break;
          case 1:
            lines.insert (lines.begin () + static_cast<long> (l), lines[l]);
            break;
          case 2:
            std::swap (lines[l], lines[pick (lines.size ())]);
            break;
          case 3:
            replace_value (lines, token ());
            break;
          case 4:
            change_number (lines);
            break;
          case 5:
            change_character (lines[l]);
            break;
          case 6:
            lines.insert (lines.begin () + static_cast<long> (l), pick (2) ? "end" : "subsection " + word ());
            break;
          case 7:
            return text.substr (0, pick (text.size () + 1));
          case 8:
            lines[l].insert (pick (lines[l].size () + 1), garbage ());
            break;
          case 9:
            lines.insert (lines.begin (), "include " + hostile_file ());
            break;
          case 10:
            repeat_block (lines);
            break;
          case 11:
            replace_value (lines, hostile_file ());
            break;
          default:
            replace_value (lines, word () + " " + token ());
        }
      return text_of (lines);
    }

    /** Paths that are not scene, mesh or packing files: a directory, devices, any text. */
    std::string
    hostile_file ()
    {
      static const std::vector<std::string> paths = {".", "..", "/", "/dev/zero", "/dev/null", "/etc/passwd",
                                                     "/proc/self/status"};
      return paths[pick (paths.size ())];
    }

    /** Repeats a subsection block right after itself, its number dropped if it had one ('Wall 2' → 'Wall'). */
    void
    repeat_block (std::vector<std::string> &lines)
    {
      std::vector<std::size_t> opens;
      for (std::size_t l = 0; l < lines.size (); ++l)
        if (lines[l].find ("subsection ") != std::string::npos)
          opens.push_back (l);
      if (opens.empty ())
        return;
      const std::size_t first = opens[pick (opens.size ())];
      std::size_t last = first;
      for (int depth = 0; last < lines.size (); ++last)
        {
          depth += lines[last].find ("subsection ") != std::string::npos ? 1 : 0;
          depth -= lines[last].find ("end") != std::string::npos && lines[last].find ("subsection ") == std::string::npos;
          if (depth == 0)
            break;
        }
      std::vector<std::string> block (lines.begin () + static_cast<long> (first),
                                      lines.begin () + static_cast<long> (std::min (last + 1, lines.size ())));
      if (!block.empty ())
        while (!block[0].empty () && std::isdigit (static_cast<unsigned char> (block[0].back ())))
          block[0].pop_back ();
      lines.insert (lines.begin () + static_cast<long> (std::min (last + 1, lines.size ())), block.begin (), block.end ());
    }

    /** Values that probe the edges of every kind of entry. */
    std::string
    token ()
    {
      static const std::vector<std::string> tokens = {
        "", "0", "-0", "1", "-1", "2", "0.5", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "1e6", "3.", ".5",
        "1,", "1, 2", "1, 2, 3", "1, 2, 3, 4", "a, b, c", "true", "false", "yes", "abc", "box", "box 0 0 0",
        "box 0 0 0 1 1 1", "box 1 1 1 0 0 0", "sphere 0 0 0 -1", "cylinder 0 0 0 0 0 0 1", "material 99",
        "all minus all", "box 0 0 0 1 1 1 minus", "table", "table 0:0", "table 1:0, 0:1", "table 0:nan",
        "table 0:1, 1e-9:1e9", "sine", "ramp 0", "constant", "linear 1e-3", "file", "nowhere.txt", "dense",
        "fcc", "random loose", "auto", "x", "xyz", "inside", "outside", "plane", "automatic", "assembled", "own",
        "concrete",
        std::string (300, '9'), std::string (5000, 'a')};
      return tokens[pick (tokens.size ())];
    }

    std::string
    word ()
    {
      static const std::vector<std::string> words = {
        "DEM", "Solid", "Concrete", "Mesh", "Simulation", "Output", "Checkpoint", "Packing", "Cohesive law",
        "Wall", "Wall 2", "Probe", "Imposed velocity", "Point load", "Initial velocity", "Gravity",
        "Rolling resistance", "Strain rate effect", "Surface load", "Load balance", "Bars", "Bond", "Tie", "Tie 2",
        "Parallel", "Material", "Nonsense", "Wal 2", "Wall2", "Probe3"};
      return words[pick (words.size ())];
    }

    std::string
    garbage ()
    {
      std::string g;
      for (std::size_t k = 0, n = 1 + pick (8); k < n; ++k)
        g += static_cast<char> (1 + pick (255));
      return g;
    }

    void
    replace_value (std::vector<std::string> &lines, const std::string &value)
    {
      std::vector<std::size_t> sets;
      for (std::size_t l = 0; l < lines.size (); ++l)
        if (lines[l].find ("set ") != std::string::npos && lines[l].find ('=') != std::string::npos)
          sets.push_back (l);
      if (sets.empty ())
        return;
      std::string &line = lines[sets[pick (sets.size ())]];
      line = line.substr (0, line.find ('=') + 1) + " " + value;
    }

    /** Scales, negates or zeroes one number of the text. */
    void
    change_number (std::vector<std::string> &lines)
    {
      for (int attempt = 0; attempt < 20; ++attempt)
        {
          std::string &line = lines[pick (lines.size ())];
          const std::size_t at = line.find_first_of ("0123456789");
          if (at == std::string::npos || line.find ('=') == std::string::npos || at < line.find ('='))
            continue;
          const std::size_t end = line.find_first_not_of ("0123456789.eE+-", at);
          const std::string number = line.substr (at, end - at);
          static const std::vector<std::string> scale = {"0", "-", "e3", "e-3", "e-9", "e12", "e-12", "00000", "9"};
          const std::string &s = scale[pick (scale.size ())];
          const std::string changed = s == "0" ? "0" : s == "-" ? "-" + number : number + s;
          line.replace (at, number.size (), changed);
          return;
        }
    }

    void
    change_character (std::string &line)
    {
      if (line.empty ())
        return;
      const std::size_t at = pick (line.size ());
      if (pick (2))
        line.erase (at, 1);
      else
        line.insert (at, 1, "aeiou =#,:\t"[pick (11)]);
    }

    std::mt19937_64 random;
  };

  /** Every shipped scene, its includes by absolute path, sorted by path. */
  std::vector<std::pair<std::string, std::string>>
  shipped_scenes ()
  {
    std::vector<std::pair<std::string, std::string>> scenes;
    const fs::path root (SPALL_SOURCE_DIR);
    for (const char *folder : {"prm", "examples", "tests/verification", "tests/mpi"})
      for (const auto &entry : fs::recursive_directory_iterator (root / folder))
        {
          const fs::path &p = entry.path ();
          if (p.extension () == ".prm" && p.string ().find ("/calibration/") == std::string::npos)
            scenes.emplace_back (fs::relative (p, root).string (), spall::scene::SceneFile (p.string ()).parsed_text ());
        }
    std::sort (scenes.begin (), scenes.end ());
    return scenes;
  }

  TEST (SceneFuzz, MutatedScenesBuildOrAreRefusedWithAMessage)
  {
    fs::create_directories (output);
    const auto scenes = shipped_scenes ();
    ASSERT_GE (scenes.size (), 15u);
    // A memory limit of 5 MB (1250 cells, 2500 DEs) keeps every case small: larger
    // scenes, and mutations that grow a scene, are refused before they are built.
    // (given as --set gives it: a second Simulation block in the file would be refused).
    const std::vector<std::string> small = {"Simulation/Memory limit=5e6"};
    // SPALL_FUZZ_SEED and SPALL_FUZZ_CASES explore further than CI does; SPALL_FUZZ_WHY=1
    // prints the start of each refusal, to see which checks the edits reach.
    const char *seed = std::getenv ("SPALL_FUZZ_SEED"), *cases = std::getenv ("SPALL_FUZZ_CASES");
    Mutator mutator (seed ? std::stoull (seed) : 20261214);
    const std::size_t n_cases = cases ? std::stoul (cases) : 3000;
    std::size_t refused = 0, worst_case = 0;
    double worst_seconds = 0.;
    const auto start = std::chrono::steady_clock::now ();
    for (std::size_t c = 0; c < n_cases; ++c)
      {
        const auto &[name, text] = scenes[c % scenes.size ()];
        const std::string mutated = mutator.mutate (text);
        const auto begin = std::chrono::steady_clock::now ();
        std::ostringstream ignored;
        bool built = true;
        try
          {
            const fs::path path = output / "case.prm";
            std::ofstream (path) << mutated;
            spall::scene::SceneFile file (path.string (), small);
            spall::scene::Scene scene (file, (output / "out").string (), ignored);
          }
        catch (const spall::base::InputError &e)
          {
            if (std::getenv ("SPALL_FUZZ_WHY"))
              std::cout << "WHY " << std::string (e.what ()).substr (0, 300) << "\n";
            built = false;
          }
        catch (const std::exception &e)
          {
            std::ofstream (output / ("defect_" + std::to_string (c) + ".prm")) << mutated;
            ADD_FAILURE () << "case " << c << " (from " << name << ", written to " << output
                           << "/defect_" << c << ".prm): not an input error: " << e.what ();
            built = false;
          }
        refused += built ? 0 : 1;
        const double took = std::chrono::duration<double> (std::chrono::steady_clock::now () - begin).count ();
        if (took > worst_seconds)
          {
            worst_seconds = took;
            worst_case = c;
          }
      }
    const double total = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    std::cout << "scene fuzz: " << n_cases << " cases from " << scenes.size () << " shipped scenes, " << refused
              << " refused with a message, " << n_cases - refused << " built; " << total << " s, slowest case "
              << worst_case << " " << worst_seconds << " s\n";
    // Both outcomes must be common, or the edits test nothing.
    EXPECT_GT (refused, n_cases / 10);
    EXPECT_GT (n_cases - refused, n_cases / 20);
  }
} // namespace
