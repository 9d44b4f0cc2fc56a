#pragma once

#include <deal.II/numerics/data_postprocessor.h>

#include <spall/base/elastic_material.h>

namespace spall::fem
{
  /**
   * DataOut fields of the solid derived from the displacement gradient: the strain and
   * stress tensors (components xx, yy, zz, xy, yz, xz) and the von Mises stress.
   */
  class StressPostprocessor : public dealii::DataPostprocessor<3>
  {
  public:
    explicit StressPostprocessor (const base::ElasticMaterial &material);
    void evaluate_vector_field (const dealii::DataPostprocessorInputs::Vector<3> &inputs,
                                std::vector<dealii::Vector<double>> &computed) const override;
    std::vector<std::string> get_names () const override;
    std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
    get_data_component_interpretation () const override;
    dealii::UpdateFlags get_needed_update_flags () const override { return dealii::update_gradients; }

  private:
    double lambda, mu;
  };
} // namespace spall::fem
