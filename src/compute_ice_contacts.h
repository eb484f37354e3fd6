/* LIGGGHTS-ICE: compute ice/contacts, the elastic energy stored in the contact law of Eqs. 1-3.
   Doc: docs/styles/compute_ice_contacts.md */

#ifdef COMPUTE_CLASS

ComputeStyle(ice/contacts,ComputeIceContacts)

#else

#ifndef LMP_COMPUTE_ICE_CONTACTS_H
#define LMP_COMPUTE_ICE_CONTACTS_H

#include "compute.h"
#include "ice_contact_law.h"

namespace LAMMPS_NS {

class ComputeIceContacts : public Compute {
 public:
  ComputeIceContacts(class LAMMPS *, int &, int, char **);
  ~ComputeIceContacts();
  void init();
  void compute_vector();

 private:
  IceContactLaw law_;
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal compute ice/contacts command: ...

The compute takes no arguments beyond 'compute ID group ice/contacts'.

E: Compute ice/contacts requires ...

The contact law of input/common/contact.in is needed: pair_style gran/ice (or gran model hooke/stiffness
tangential history), three history values per contact, with the stiffnesses kn and kt given
by fix property/global.

*/
