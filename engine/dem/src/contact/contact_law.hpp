// The full contact law: one sub-model of each kind (contact/registry.hpp), combined. The run's
// choice is resolved once into AnyContactLaw, a std::variant over every combination of
// registered models, so the force pass is compiled for the combination it runs and calls its
// models statically.
#pragma once
#include <algorithm>
#include <array>
#include <variant>

#include "contact/contact_history.hpp"
#include "contact/registry.hpp"

namespace repose::contact {

template <class Normal, class Damping, class Tangential, class Rolling, class Cohesion>
struct ContactLaw {
  Normal normal;
  Damping damping;
  Tangential tangential;
  Rolling rolling;
  Cohesion cohesion;
  static constexpr bool kNeedsSpinDirection = Rolling::kNeedsSpinDirection;

  // j_is_body: false for a wall (it takes no torque and has no spin).
  ContactOutput evaluate(const PairConstants& pk, const ContactInput& c, ContactHistory& h,
                         bool j_is_body) const {
    ContactOutput out;
    Vec3* const slot = h.slot.data();
    const NormalResult nr = normal.evaluate(pk, c, slot + kNormalSlot);
    const DampingResult dr = damping.evaluate(pk, c, nr, slot + kDampingSlot);
    const double vn = c.v_rel.dot(c.normal);
    const double fn_damp = -dr.normal * vn;
    // As in EDEM and LIGGGHTS (limitForce off) the damped normal force is not clipped at zero:
    // the restitution formula for beta assumes the unclipped dashpot (clipping it turns
    // e = 0.37 into a measured 0.45).
    double fn = nr.force + fn_damp;
    fn -= cohesion.force(pk, c, nr, slot + kCohesionSlot);
    out.normal_force = std::max(0.0, fn);
    const Vec3 ft = tangential.evaluate(pk, c, nr, dr.tangential, out.normal_force,
                                        slot + kTangentialSlot);
    out.force_on_i = fn * c.normal + ft;
    rolling.evaluate(pk, c, nr, out.normal_force, j_is_body, slot + kRollingSlot, out);
    return out;
  }
};

namespace detail {
template <class... T>
struct TypeList {};
template <class... Lists>
struct Concat {
  using type = TypeList<>;
};
template <class... A>
struct Concat<TypeList<A...>> {
  using type = TypeList<A...>;
};
template <class... A, class... B, class... Rest>
struct Concat<TypeList<A...>, TypeList<B...>, Rest...> {
  using type = typename Concat<TypeList<A..., B...>, Rest...>::type;
};
// Every ContactLaw<...> that picks one model from each list, after the models already chosen.
template <class Chosen, class... Lists>
struct Product;
template <class... Chosen>
struct Product<TypeList<Chosen...>> {
  using type = TypeList<ContactLaw<Chosen...>>;
};
template <class... Chosen, class... Models, class... Rest>
struct Product<TypeList<Chosen...>, ModelList<Models...>, Rest...> {
  using type =
      typename Concat<typename Product<TypeList<Chosen..., Models>, Rest...>::type...>::type;
};
template <class L>
struct AsVariant;
template <class... T>
struct AsVariant<TypeList<T...>> {
  using type = std::variant<std::monostate, T...>;
};
}  // namespace detail

// std::monostate only until the run's law is made (make_contact_law).
using AnyContactLaw = typename detail::AsVariant<
    typename detail::Product<detail::TypeList<>, NormalModels, DampingModels, TangentialModels,
                             RollingModels, CohesionModels>::type>::type;

// The law of a resolved choice (every model registered, parameters checked by the parser).
inline AnyContactLaw make_contact_law(const ContactChoice& choice) {
  AnyContactLaw law;
  NormalModels::with(choice[ContactKind::kNormal], [&](auto n) {
    DampingModels::with(choice[ContactKind::kDamping], [&](auto d) {
      TangentialModels::with(choice[ContactKind::kTangential], [&](auto t) {
        RollingModels::with(choice[ContactKind::kRolling], [&](auto r) {
          CohesionModels::with(choice[ContactKind::kCohesion], [&](auto c) {
            law = ContactLaw<decltype(n), decltype(d), decltype(t), decltype(r), decltype(c)>{
                n, d, t, r, c};
          });
        });
      });
    });
  });
  return law;
}

}  // namespace repose::contact
