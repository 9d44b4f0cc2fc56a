#include <spall/contact/contact_accounts.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/reductions.h>

namespace spall::contact
{
  void
  ContactAccounts::add_columns (const std::string &name, std::vector<std::string> &names)
  {
    for (const char *c : {" force x", " force y", " force z", " penetration", " contacts"})
      names.push_back (name + c);
  }

  void
  ContactAccounts::add_values (std::vector<double> &values) const
  {
    std::vector<base::ExactVec3> total{force};
    parallel::sum_in_place (total);
    const base::Vec3 f = total[0].value ();
    values.insert (values.end (), {f.x, f.y, f.z, parallel::max (largest_overlap), parallel::sum (active)});
  }

  void
  ContactAccounts::add_summary (io::JsonObject &o) const
  {
    o.set ("friction work", parallel::sum (friction_work));
    o.set ("contacts at the end", parallel::sum (active));
  }
} // namespace spall::contact
