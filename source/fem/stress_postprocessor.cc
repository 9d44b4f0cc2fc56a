#include <spall/fem/stress_postprocessor.h>

#include <cmath>

namespace spall::fem
{
  StressPostprocessor::StressPostprocessor (const base::ElasticMaterial &material)
    : lambda (material.lame_lambda ()), mu (material.shear_modulus ())
  {}

  namespace
  {
    const unsigned int row[6] = {0, 1, 2, 0, 1, 0}, column[6] = {0, 1, 2, 1, 2, 2};
    const char *suffix[6] = {"xx", "yy", "zz", "xy", "yz", "xz"};
  } // namespace

  void
  StressPostprocessor::evaluate_vector_field (const dealii::DataPostprocessorInputs::Vector<3> &inputs,
                                              std::vector<dealii::Vector<double>> &computed) const
  {
    for (unsigned int q = 0; q < inputs.solution_gradients.size (); ++q)
      {
        double strain[3][3], stress[3][3];
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            strain[i][j] = 0.5 * (inputs.solution_gradients[q][i][j] + inputs.solution_gradients[q][j][i]);
        const double trace = strain[0][0] + strain[1][1] + strain[2][2];
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            stress[i][j] = 2. * mu * strain[i][j] + (i == j ? lambda * trace : 0.);
        for (unsigned int c = 0; c < 6; ++c)
          {
            computed[q][c] = strain[row[c]][column[c]];
            computed[q][6 + c] = stress[row[c]][column[c]];
          }
        const double s = (stress[0][0] + stress[1][1] + stress[2][2]) / 3.;
        double j2 = 0.;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              const double deviator = stress[i][j] - (i == j ? s : 0.);
              j2 += 0.5 * deviator * deviator;
            }
        computed[q][12] = std::sqrt (3. * j2);
      }
  }

  std::vector<std::string>
  StressPostprocessor::get_names () const
  {
    std::vector<std::string> names;
    for (const char *what : {"strain_", "stress_"})
      for (const char *s : suffix)
        names.push_back (std::string (what) + s);
    names.push_back ("von_Mises_stress");
    return names;
  }

  std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
  StressPostprocessor::get_data_component_interpretation () const
  {
    return std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> (
      13, dealii::DataComponentInterpretation::component_is_scalar);
  }
} // namespace spall::fem
