#include <spall/base/parameters.h>
#include <spall/base/text.h>

#include <deal.II/base/utilities.h>

#include <memory>
#include <sstream>

namespace spall::base
{
  namespace
  {
    std::string
    with_unit (const std::string &unit, const std::string &doc)
    {
      return unit.empty () ? doc : "[" + unit + "] " + doc;
    }

    /**
     * deal.II's pattern, which also requires a finite number that a double holds:
     * deal.II's own accepts 1e-400000, on which get_double() then fails.
     */
    class FiniteDouble : public dealii::Patterns::Double
    {
    public:
      FiniteDouble (const double min, const double max) : Double (min, max), min (min), max (max) {}

      bool
      match (const std::string &test) const override
      {
        double value = 0.;
        return Double::match (test) && read_number (test, value);
      }

      std::unique_ptr<dealii::Patterns::PatternBase>
      clone () const override
      {
        return std::make_unique<FiniteDouble> (min, max);
      }

    private:
      double min, max;
    };
  } // namespace

  void
  declare_double (dealii::ParameterHandler &prm, const std::string &name,
                  const double default_value, const double min, const double max,
                  const std::string &unit, const std::string &doc)
  {
    prm.declare_entry (name, exact_text (default_value), FiniteDouble (min, max),
                       with_unit (unit, doc));
  }

  void
  declare_integer (dealii::ParameterHandler &prm, const std::string &name,
                   const long default_value, const long min, const long max,
                   const std::string &doc)
  {
    prm.declare_entry (name, std::to_string (default_value),
                       dealii::Patterns::Integer (static_cast<int> (min), static_cast<int> (max)),
                       doc);
  }

  std::string
  to_string (const Vec3 &v)
  {
    return exact_text (v.x) + ", " + exact_text (v.y) + ", " + exact_text (v.z);
  }

  void
  declare_vec3 (dealii::ParameterHandler &prm, const std::string &name,
                const Vec3 &default_value, const double min, const double max,
                const std::string &unit, const std::string &doc)
  {
    prm.declare_entry (name, to_string (default_value),
                       dealii::Patterns::List (FiniteDouble (min, max), 3, 3, ","),
                       with_unit (unit, doc));
  }

  void
  declare_bool (dealii::ParameterHandler &prm, const std::string &name,
                const bool default_value, const std::string &doc)
  {
    prm.declare_entry (name, default_value ? "true" : "false", dealii::Patterns::Bool (), doc);
  }

  void
  declare_choice (dealii::ParameterHandler &prm, const std::string &name,
                  const std::string &default_value, const std::string &choices,
                  const std::string &doc)
  {
    prm.declare_entry (name, default_value, dealii::Patterns::Selection (choices), doc);
  }

  void
  declare_string (dealii::ParameterHandler &prm, const std::string &name,
                  const std::string &default_value, const std::string &doc)
  {
    prm.declare_entry (name, default_value, dealii::Patterns::Anything (), doc);
  }

  Vec3
  get_vec3 (const dealii::ParameterHandler &prm, const std::string &name)
  {
    // The pattern of declare_vec3 has checked three finite numbers.
    const auto parts = dealii::Utilities::split_string_list (prm.get (name), ',');
    Vec3 v;
    for (unsigned int d = 0; d < 3; ++d)
      read_number (parts.at (d), v[d]);
    return v;
  }
} // namespace spall::base
