#include <spall/base/text.h>
#include <spall/base/exceptions.h>
#include <spall/base/time_function.h>

#include <algorithm>
#include <sstream>

namespace spall::base
{
  namespace
  {
    double
    parse_number (const std::string &text, const std::string &where)
    {
      double x = 0.;
      check_input (read_number (text, x),
                   where + ": '" + text + "' is not a number. Expected " + TimeFunction::syntax ());
      return x;
    }
  } // namespace

  std::string
  TimeFunction::syntax ()
  {
    return "'constant', 'step T0' or 'table t0:v0, t1:v1, ...' (times in s, increasing)";
  }

  TimeFunction
  TimeFunction::parse (const std::string &raw, const std::string &where)
  {
    const std::string text = trim (raw);
    TimeFunction f;
    if (text == "constant")
      return f;
    if (text.rfind ("step", 0) == 0)
      {
        const double t0 = parse_number (trim (text.substr (4)), where);
        f.times = {t0, t0};
        f.values = {0., 1.};
        return f;
      }
    check_input (text.rfind ("table", 0) == 0,
                 where + ": unknown time function '" + text + "'. Expected " + syntax ());
    f.times.clear ();
    f.values.clear ();
    std::stringstream points (text.substr (5));
    std::string point;
    while (std::getline (points, point, ','))
      {
        const auto colon = point.find (':');
        check_input (colon != std::string::npos,
                     where + ": table point '" + trim (point) + "' lacks ':'. Expected " + syntax ());
        f.times.push_back (parse_number (trim (point.substr (0, colon)), where));
        f.values.push_back (parse_number (trim (point.substr (colon + 1)), where));
        check_input (f.times.size () == 1 || f.times.back () > f.times[f.times.size () - 2],
                     where + ": table times must increase strictly");
      }
    check_input (!f.times.empty (), where + ": empty table. Expected " + syntax ());
    return f;
  }

  double
  TimeFunction::value (const double t) const
  {
    if (t < times.front ())
      return values.front ();
    if (t >= times.back ())
      return values.back ();
    const auto upper = std::upper_bound (times.begin (), times.end (), t);
    const std::size_t i = static_cast<std::size_t> (upper - times.begin ());
    const double w = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return (1. - w) * values[i - 1] + w * values[i];
  }

  double
  TimeFunction::antiderivative (const double t) const
  {
    if (t <= times.front ())
      return values.front () * (t - times.front ());
    double sum = 0.;
    for (std::size_t i = 1; i < times.size (); ++i)
      {
        if (t <= times[i])
          return sum + 0.5 * (values[i - 1] + value (t)) * (t - times[i - 1]);
        sum += 0.5 * (values[i - 1] + values[i]) * (times[i] - times[i - 1]);
      }
    return sum + values.back () * (t - times.back ());
  }

  double
  TimeFunction::integral (const double t) const
  {
    return antiderivative (t) - antiderivative (0.);
  }
} // namespace spall::base
