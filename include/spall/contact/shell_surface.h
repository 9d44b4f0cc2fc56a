#pragma once

#include <spall/contact/contact_surface.h>

namespace spall::fem
{
  class ShellPart;
}

namespace spall::contact
{
  /**
   * The shell's surface: each cell a facet of its four nodes, the mid-surface with two
   * sides at half the cell's current thickness; its owned nodes with half the largest
   * thickness of their cells. Contacts push the nodes' translations: the moment of a
   * friction force about the mid-surface (its arm is half the thickness) is left out,
   * as the slip is taken at the mid-surface's velocity, so that the work of the two
   * stays consistent (SHELLS.md B3).
   */
  class ShellSurface : public ContactSurface
  {
  public:
    explicit ShellSurface (fem::ShellPart &shell);

    time::Part &part () const override;
    time::DofView dofs () const override;
    std::vector<ContactNode> owned_nodes () const override;

  protected:
    void collect_faces (std::vector<Face> &faces) const override;
    const dealii::IndexSet &owned_dofs () const override;
    const Vector &displacement () const override;
    const Vector &velocity () const override;
    const Vector &mass () const override;
    void begin_motion () override;
    double half_thickness (const Face &face) const override;

  private:
    fem::ShellPart &shell;
  };
} // namespace spall::contact
