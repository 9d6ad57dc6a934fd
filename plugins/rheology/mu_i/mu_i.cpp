// The mu(I) rheology (Jop, Forterre & Pouliquen 2006) as an effective viscosity: the shear
// stress is mu(I) p', regularised the Papanastasiou way (Eq. exponential of Sec. 2.2),
//   eta = min(eta_max, eta_0 + mu(I) p' (1 - exp(-m s)) / (2 s)),  s = ||E'||, gdot = 2 s
// (simple shear: ||E'|| = |du/dy| / 2, docs/paper_notes.md, erratum 5). eta_0 is a small base viscosity, not
// in Jop et al.: it keeps eta > 0 where p' = 0 (free surface, a grain column's top) so the viscous
// operators never see a zero viscosity. The yield stress it reports is mu_s p'.
#include "mu_i_law.hpp"
#include "viscoplastic/drucker_prager.hpp"
#include "viscoplastic/regularisation.hpp"

#include "wcmps/sdk.hpp"

namespace {

using namespace wcmps;
using namespace wcmps::rheology;

class MuI final : public RheologyModel {
 public:
  explicit MuI(const ParameterValues& p)
      : mu_s_(p.real("mu_s")),
        mu_2_(p.real("mu_2")),
        I0_(p.real("I0")),
        grain_diameter_(p.real("grain_diameter")),
        grain_density_(p.real("grain_density")),
        m_(p.real("m")),
        eta_max_(p.real("eta_max")),
        eta_0_(p.real("eta_0")) {
    if (!(mu_2_ >= mu_s_))
      throw InputError(
          fmt::format("{}.mu_2: expected mu_2 >= mu_s = {} (friction grows with I), found {}", p.path(), mu_s_, mu_2_));
    if (!(eta_max_ > eta_0_))
      throw InputError(
          fmt::format("{}.eta_max: expected a cap above the base viscosity eta_0 = {} Pa s ({}.eta_0), found {}; "
                      "expected {}.eta_max > {} Pa s, or a smaller {}.eta_0",
                      p.path(), eta_0_, p.path(), eta_max_, p.path(), eta_0_, p.path()));
  }

  void evaluate(const RheologyBlock& b) const noexcept override {
    for (std::size_t i = 0; i < b.count; ++i) {
      const Real s = b.strain_rate_norm[i];
      const Real p_raw = b.effective_pressure ? b.effective_pressure[i] : 0.0;
      const Real p = p_raw < 0.0 ? 0.0 : p_raw;  // p' clamped at >= 0, as for Drucker-Prager
      const Real mu = mu_of_inertial_number(mu_s_, mu_2_, I0_, grain_diameter_, grain_density_, 2.0 * s, p);
      const Real eta = capped(eta_0_ + mu * p * exponential_factor(m_, s), eta_max_);
      b.viscosity[i] = eta;
      // The static yield stress: Drucker-Prager without cohesion, mu_s p'.
      const Real tau_y = drucker_prager_yield_stress(0.0, mu_s_, p);
      if (b.yield_stress) b.yield_stress[i] = tau_y;
      if (b.yielded) b.yielded[i] = yielded(eta, s, tau_y) ? 1 : 0;
    }
  }

  FieldUse fields() const override {
    return {{std::string(wcmps::fields::strain_rate.name), std::string(wcmps::fields::effective_pressure.name)},
            {std::string(wcmps::fields::yield_stress.name), std::string(wcmps::fields::yielded.name)}};
  }
  Real viscosity_bound() const noexcept override { return eta_max_; }

 private:
  Real mu_s_, mu_2_, I0_, grain_diameter_, grain_density_, m_, eta_max_, eta_0_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("mu_s", "-", std::nullopt, Range::non_negative(),
         "static friction coefficient mu_s (glass beads, Jop et al. 2006: tan(20.9 deg) = 0.3819)");
  t.real("mu_2", "-", std::nullopt, Range::non_negative(),
         "limiting friction coefficient at large I, >= mu_s (glass beads: tan(32.76 deg) = 0.6435)");
  t.real("I0", "-", std::nullopt, Range::positive(), "inertial number scale I0 (glass beads: 0.279)");
  t.real("grain_diameter", "m", std::nullopt, Range::positive(), "grain diameter d of I = gdot d / sqrt(p' / rho_g)");
  t.real("grain_density", "kg/m^3", std::nullopt, Range::positive(), "grain material density rho_g of I");
  t.real("m", "s", std::nullopt, Range::positive(),
         "growth parameter m of the exponential regularisation of the stress mu(I) p'");
  t.real("eta_max", "Pa s", std::nullopt, Range::positive(),
         "viscosity cap, above eta_0 (the regularised viscosity grows like m mu_s p' / 2 as ||E'|| -> 0)");
  t.real("eta_0", "Pa s", 1e-3, Range::positive(),
         "base viscosity added to eta so that eta > 0 where p' = 0 (not in Jop et al.; water's 1e-3 by default)");
  registry.add<MuI>("mu_i", "mu(I) granular rheology (Jop, Forterre & Pouliquen 2006), exponential regularisation",
                    std::move(t));
}

}  // namespace

WCMPS_PLUGIN("mu_i", "1.0.0", register_models)
