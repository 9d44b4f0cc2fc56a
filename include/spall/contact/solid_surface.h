#pragma once

#include <spall/contact/contact_surface.h>

namespace spall::fem
{
  class SolidPart;
}

namespace spall::contact
{
  /**
   * The FE solid's surface: the faces of the cells it fills that lie on the mesh's
   * boundary or against a void cell (fem::SolidPart `Region`), one-sided (outward), and
   * its owned nodes.
   */
  class SolidSurface : public ContactSurface
  {
  public:
    explicit SolidSurface (fem::SolidPart &solid);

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
    void end_motion () override;

  private:
    fem::SolidPart &solid;
  };

} // namespace spall::contact
