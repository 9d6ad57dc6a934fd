// Viscoplastic rheologies of Sec. 2.2: Herschel-Bulkley `herschel_bulkley` (Eq. H-B) and Bingham
// `bingham` (its beta = 1 case), regularised by Papanastasiou's exponential (Eq. exponential) or
// bi-viscously (Eq. bi-viscous), with the Drucker-Prager yield stress tau_y = c + mu_s p'.
#include "drucker_prager.hpp"
#include "regularisation.hpp"

#include "wcmps/sdk.hpp"

#include <algorithm>
#include <limits>
#include <optional>

namespace {

using namespace wcmps;
using namespace wcmps::rheology;

constexpr Real infinity = std::numeric_limits<Real>::infinity();

// The constants of one viscoplastic phase, read from a validated parameter object and checked
// across keys (what a parameter table cannot express). Errors name the key's scene path.
struct Settings {
  bool biviscous = false;
  Real eta_0 = 0, beta = 1, m = 0;
  Real eta_max = infinity;  // +inf: no cap
  Real eta_min = 0;         // a floor where the law vanishes (beta > 1 without yield stress, at rest)
  Real cohesion = 0, mu_s = 0;
};

Settings read_settings(const ParameterValues& p, Real beta) {
  const std::string& path = p.path();
  Settings s;
  s.biviscous = p.string("regularisation") == "biviscous";
  s.eta_0 = p.real("eta_0");
  s.beta = beta;
  s.cohesion = p.real("cohesion");

  // m and eta_max by the regularisation, mu_s or the angle: the table's rules (viscoplastic_table).
  s.m = p.optional_real("m").value_or(0);
  const std::optional<Real> eta_max = p.optional_real("eta_max");
  if (!eta_max && beta < 1)
    throw InputError(
        fmt::format("{}.eta_max: missing required key when beta < 1 (found beta = {}): eta_0 "
                    "||E'||^(beta - 1) has no bound as ||E'|| -> 0; expected a real number in (0, inf) "
                    "[Pa s] (the viscosity cap)",
                    path, beta));
  // The cap lies above the plastic viscosity eta_0 (beta = 1: below it the cap would replace the law
  // at every rate). For beta != 1, eta_0 is in Pa s^beta and the cap in Pa s: no comparison holds.
  if (eta_max && beta == 1 && !(*eta_max > s.eta_0))
    throw InputError(
        fmt::format("{}.eta_max: expected a cap above the plastic viscosity eta_0 = {} Pa s ({}.eta_0), found {}; "
                    "expected {}.eta_max > {} Pa s, or a smaller {}.eta_0",
                    path, s.eta_0, path, *eta_max, path, s.eta_0, path));
  s.eta_max = eta_max.value_or(infinity);
  // Shear-thickening (beta > 1): eta_0 ||E'||^(beta - 1) vanishes at rest, and where the yield
  // stress is 0 too the viscosity would be 0, which the viscous operators (a harmonic mean of
  // eta_i and eta_j) cannot take: a floor is needed then.
  const std::optional<Real> eta_min = p.optional_real("eta_min");
  if (!eta_min && beta > 1 && s.cohesion == 0)
    throw InputError(
        fmt::format("{}.eta_min: missing required key when beta > 1 without cohesion (found beta = {}): eta_0 "
                    "||E'||^(beta - 1) vanishes as ||E'|| -> 0 where the yield stress is 0; expected a real number in "
                    "(0, inf) [Pa s] (the viscosity floor)",
                    path, beta));
  if (eta_min && !(*eta_min < s.eta_max))
    throw InputError(
        fmt::format("{}.eta_min: expected a floor below eta_max = {} Pa s, found {}", path, s.eta_max, *eta_min));
  s.eta_min = eta_min.value_or(0);

  const std::optional<Real> mu_s = p.optional_real("mu_s");
  const std::optional<Real> angle = p.optional_real("friction_angle_deg");
  if (mu_s) s.mu_s = *mu_s;
  if (angle)
    s.mu_s = friction_coefficient(*angle, p.string("friction_law") == "tan" ? FrictionLaw::tan : FrictionLaw::sin);
  return s;
}

class Viscoplastic : public RheologyModel {
 public:
  Viscoplastic(const ParameterValues& p, Real beta) : s_(read_settings(p, beta)) {}

  void evaluate(const RheologyBlock& b) const noexcept override {
    if (s_.biviscous)
      fill(b,
           [this](Real rate, Real tau_y) { return biviscous_viscosity(tau_y, s_.eta_0, s_.beta, s_.eta_max, rate); });
    else
      fill(b, [this](Real rate, Real tau_y) {
        return exponential_viscosity(tau_y, s_.eta_0, s_.beta, s_.m, s_.eta_max, rate);
      });
  }

  FieldUse fields() const override {
    std::vector<std::string> reads{std::string(wcmps::fields::strain_rate.name)};
    if (s_.mu_s > 0) reads.emplace_back(wcmps::fields::effective_pressure.name);
    return {reads, {std::string(wcmps::fields::yield_stress.name), std::string(wcmps::fields::yielded.name)}};
  }

  // The cap when there is one; else, for the exponential Bingham law with a constant yield stress
  // (mu_s = 0), its value at ||E'|| = 0, eta_0 + m c / 2 (docs/paper_notes.md, "Regularised viscosity"), computed by the same
  // function as evaluate() so that eta <= bound holds exactly; else (tau_y grows with p' and no
  // cap) +inf: the core then treats the bound as unknown (numerics.viscous_integration "auto"
  // turns implicit, and the explicit limit uses the largest viscosity of the field each step).
  Real viscosity_bound() const noexcept override {
    Real natural = infinity;
    if (!s_.biviscous && s_.beta == 1 && s_.mu_s == 0)
      natural = exponential_viscosity(s_.cohesion, s_.eta_0, 1.0, s_.m, infinity, 0.0);
    return std::min(natural, s_.eta_max);
  }

 private:
  template <class Law>
  void fill(const RheologyBlock& b, Law law) const noexcept {
    // Without friction the yield stress is the cohesion: p' is not read (it may be absent).
    const Real* p = s_.mu_s > 0 ? b.effective_pressure : nullptr;
    for (std::size_t i = 0; i < b.count; ++i) {
      const Real tau_y = drucker_prager_yield_stress(s_.cohesion, s_.mu_s, p ? p[i] : 0.0);
      const Real eta = floored(law(b.strain_rate_norm[i], tau_y), s_.eta_min);
      b.viscosity[i] = eta;
      if (b.yield_stress) b.yield_stress[i] = tau_y;
      if (b.yielded) b.yielded[i] = yielded(eta, b.strain_rate_norm[i], tau_y) ? 1 : 0;
    }
  }

  Settings s_;
};

class HerschelBulkley final : public Viscoplastic {
 public:
  explicit HerschelBulkley(const ParameterValues& p) : Viscoplastic(p, p.real("beta")) {}
};

class Bingham final : public Viscoplastic {
 public:
  explicit Bingham(const ParameterValues& p) : Viscoplastic(p, 1.0) {}
};

ParameterTable viscoplastic_table(bool herschel_bulkley) {
  ParameterTable t;
  if (herschel_bulkley) {
    t.real("eta_0", "Pa s^beta", std::nullopt, Range::positive(), "consistency index eta_0 (Eq. H-B)");
    t.real("beta", "-", std::nullopt, Range::open_closed(0, 2),
           "flow behaviour index (Eq. H-B): 1 is Bingham, < 1 shear-thinning (then eta_max is required), > 1 "
           "shear-thickening");
  } else {
    t.real("eta_0", "Pa s", std::nullopt, Range::positive(), "plastic viscosity eta_0 (Eq. H-B with beta = 1)");
  }
  t.choice("regularisation", {"exponential", "biviscous"}, std::string("exponential"),
           "exponential (Papanastasiou, Eq. exponential; needs m) or biviscous (Eq. bi-viscous; needs eta_max)");
  t.optional_real("m", "s", Range::positive(),
                  "growth parameter m of the exponential regularisation (required with it, refused with biviscous)");
  t.optional_real("eta_max", "Pa s", Range::positive(),
                  herschel_bulkley ? "viscosity cap (above eta_0 where beta = 1): required for beta < 1 and for "
                                     "biviscous, optional otherwise (for beta > 1 the viscous time-step limit follows "
                                     "the field's largest viscosity)"
                                   : "viscosity cap, above eta_0: required for biviscous, optional for exponential");
  t.optional_real("eta_min", "Pa s", Range::positive(),
                  herschel_bulkley ? "viscosity floor: required for beta > 1 without cohesion (the law vanishes at "
                                     "rest), optional otherwise"
                                   : "viscosity floor, optional");
  t.real("cohesion", "Pa", 0.0, Range::non_negative(), "cohesion c of the yield stress tau_y = c + mu_s p'");
  t.optional_real("mu_s", "-", Range::non_negative(),
                  "friction coefficient mu_s of tau_y = c + mu_s p'; unset with friction_angle_deg unset: mu_s = 0");
  t.optional_real("friction_angle_deg", "deg", Range{0.0, 90.0, false, true},
                  "friction (repose) angle theta_r giving mu_s by friction_law; not together with mu_s");
  t.choice("friction_law", {"sin", "tan"}, std::string("sin"),
           "mu_s = sin(theta_r) (the paper, plane strain) or tan(theta_r); used with friction_angle_deg");
  t.required_if("m", "regularisation", {"exponential"}, "Papanastasiou's growth parameter m")
      .only_if("m", "regularisation", {"exponential"})
      .required_if("eta_max", "regularisation", {"biviscous"}, "the viscosity of the unyielded material")
      .one_of({"mu_s", "friction_angle_deg"}, false);
  return t;
}

void register_models(Registry& registry) {
  registry.add<HerschelBulkley>(
      "herschel_bulkley", "Herschel-Bulkley viscoplastic law, exponential or bi-viscous, Drucker-Prager yield stress",
      viscoplastic_table(true));
  registry.add<Bingham>("bingham", "Bingham plastic (Herschel-Bulkley with beta = 1), Drucker-Prager yield stress",
                        viscoplastic_table(false));
}

}  // namespace

WCMPS_PLUGIN("viscoplastic", "1.0.0", register_models)
