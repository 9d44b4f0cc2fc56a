#include <deal.II/base/parameter_handler.h>

#include <spall/base/parameters.h>
#include <spall/parallel/load_balance_settings.h>

namespace spall::parallel
{
  void
  LoadBalanceSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Parallel");
    base::declare_double (prm, "Imbalance threshold", 1.1, 1., 100., "-",
                          "Under mpirun: repartition the host mesh (p4est, cells weighted by "
                          "their DEs and links) when the most loaded rank carries more than "
                          "this times the mean load; checked at start and at every "
                          "redistribution of the DEs. 1 repartitions at every check.");
    prm.leave_subsection ();
  }

  void
  LoadBalanceSettings::parse_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Parallel");
    imbalance_threshold = prm.get_double ("Imbalance threshold");
    prm.leave_subsection ();
  }
} // namespace spall::parallel
