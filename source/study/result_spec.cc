#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/scene/name_suggestion.h>
#include <spall/study/result_spec.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace spall::study
{
  namespace
  {
    const std::map<std::string, ResultSpec::Reduction> reductions = {
      {"summary", ResultSpec::Reduction::summary}, {"max", ResultSpec::Reduction::max},
      {"min", ResultSpec::Reduction::min},         {"absmax", ResultSpec::Reduction::absmax},
      {"final", ResultSpec::Reduction::final},     {"integral", ResultSpec::Reduction::integral}};

    std::string
    grammar (const std::string &text)
    {
      return "--result '" + text + "': expected [LABEL =] [-]REDUCTION(ARGUMENT) [* FACTOR], REDUCTION one of "
             "summary (ARGUMENT a key path of summary.json, e.g. 'energy/balance error'), max, min, absmax, "
             "final, integral (of the history.csv column ARGUMENT)";
    }

    /** ", did you mean 'NAME'?" for the closest of @p names, or "". */
    std::string
    closest_of (const std::string &wrong, const std::vector<std::string> &names)
    {
      const std::string name = scene::closest_name (wrong, names);
      return name.empty () ? "" : "; did you mean '" + name + "'?";
    }

    double
    reduce_column (const ResultSpec &spec, const io::History &history)
    {
      if (std::find (history.columns.begin (), history.columns.end (), spec.argument) == history.columns.end ())
        throw base::InputError ("--result '" + spec.label + "': history.csv has no column '" + spec.argument + "'" +
                                closest_of (spec.argument, history.columns));
      const std::vector<double> values = history.column (spec.argument);
      base::check_input (!values.empty (), "--result '" + spec.label + "': history.csv has no rows");
      switch (spec.reduction)
        {
          case ResultSpec::Reduction::max:
            return *std::max_element (values.begin (), values.end ());
          case ResultSpec::Reduction::min:
            return *std::min_element (values.begin (), values.end ());
          case ResultSpec::Reduction::absmax:
            return std::abs (*std::max_element (values.begin (), values.end (), [] (double a, double b) {
              return std::abs (a) < std::abs (b);
            }));
          case ResultSpec::Reduction::final:
            return values.back ();
          default:
            break;
        }
      const std::vector<double> time = history.column ("time"); // trapezoidal integral over time
      double sum = 0.;
      for (std::size_t k = 1; k < values.size (); ++k)
        sum += 0.5 * (values[k] + values[k - 1]) * (time[k] - time[k - 1]);
      return sum;
    }
  } // namespace

  ResultSpec
  ResultSpec::parse (const std::string &text)
  {
    ResultSpec spec;
    // The label is what comes before the first '=' (it may hold parentheses: "f (MPa)").
    const auto equal = text.find ('=');
    const std::string expression = equal == std::string::npos ? text : text.substr (equal + 1);
    spec.label = base::trim (equal == std::string::npos ? text : text.substr (0, equal));
    const auto open = expression.find ('('), close = expression.rfind (')');
    base::check_input (open != std::string::npos && close != std::string::npos && close > open + 1,
                       grammar (text));
    std::string head = base::trim (expression.substr (0, open));
    if (!head.empty () && head[0] == '-')
      {
        spec.factor = -1.;
        head = base::trim (head.substr (1));
      }
    const auto found = reductions.find (head);
    base::check_input (found != reductions.end (), grammar (text) + "; '" + head + "' is not a reduction");
    spec.reduction = found->second;
    spec.argument = base::trim (expression.substr (open + 1, close - open - 1));
    const std::string tail = base::trim (expression.substr (close + 1));
    if (!tail.empty ())
      {
        double factor = 0.;
        base::check_input (tail[0] == '*' && base::read_number (tail.substr (1), factor),
                           grammar (text) + "; after ')' only '* FACTOR' may follow");
        spec.factor *= factor;
      }
    base::check_input (!spec.label.empty () && !spec.argument.empty (), grammar (text));
    return spec;
  }

  double
  ResultSpec::evaluate (const io::FlatJson &summary, const io::History &history) const
  {
    if (reduction != Reduction::summary)
      return factor * reduce_column (*this, history);
    const auto found = summary.numbers.find (argument);
    if (found != summary.numbers.end ())
      return factor * found->second;
    std::vector<std::string> keys;
    for (const auto &[key, value] : summary.numbers)
      keys.push_back (key);
    throw base::InputError ("--result '" + label + "': summary.json has no number '" + argument + "'" +
                            closest_of (argument, keys));
  }
} // namespace spall::study
