// Scores, augmented refits and the decision rule on constructed linear problems whose truth is
// known (linear_problem.hpp): r = J dp + s_true theta + noise.
#include <catch2/catch.hpp>

#include <random>

#include <gsl/gsl_cdf.h>

#include "linear_problem.hpp"
#include "repose/discrepancy/decision.hpp"

using namespace repose::discrepancy;
using linear_problem::Problem;

namespace {

constexpr int kSignature = 0, kMimic = 1, kOrthogonal = 2;

struct Outcome {
  Attribution a;
  Decision d;
};

Outcome analyse(const Problem& p, const Eigen::VectorXd& r) {
  Attribution a = attribute(r, p.weights, p.calibration, p.candidates);
  Decision d = decide(a, p.deltas);
  return {std::move(a), std::move(d)};
}

double theta_of(const CandidateScore& c) {
  return c.augmented->coefficients[2];
}
double theta_se_of(const CandidateScore& c) {
  return std::sqrt(c.augmented->covariance(2, 2));
}

}  // namespace

TEST_CASE("a hidden effect with a signature is named and its strength recovered", "[discrepancy]") {
  const Problem p = linear_problem::make_problem();
  const Eigen::Vector2d dp(0.3, -0.5);
  const double theta = 2.0;
  std::mt19937_64 rng(2021);
  const auto [a, d] = analyse(p, linear_problem::observe(p, dp, kSignature, theta, rng));

  CHECK(a.base.dof == 6);
  REQUIRE(a.base.p);
  CHECK(*a.base.p < 1e-4);
  const auto& sig = a.candidates[kSignature];
  const auto& mimic = a.candidates[kMimic];
  const auto& orth = a.candidates[kOrthogonal];
  CHECK(sig.unabsorbed_norm == Approx(3.0).epsilon(1e-10));  // as constructed
  CHECK(mimic.unabsorbed_norm == Approx(0.3).epsilon(1e-10));
  CHECK(orth.unabsorbed_norm == Approx(3.0).epsilon(1e-10));
  CHECK(orth.cosine < 1e-10);
  CHECK(mimic.cosine > 0.99);
  CHECK(sig.identifiable);
  CHECK_FALSE(mimic.identifiable);
  CHECK_FALSE(mimic.t);
  CHECK(orth.identifiable);

  REQUIRE(d.outcome == repose::discrepancy::Outcome::effect_chosen);
  REQUIRE(d.chosen);
  CHECK(*d.chosen == static_cast<std::size_t>(kSignature));
  CHECK(*sig.t > 15.0);
  CHECK(*sig.t > 5.0 * *orth.t);
  CHECK(*sig.p < *d.candidate_threshold);
  CHECK(*d.candidate_threshold == Approx(0.05 / 3));

  // theta is recovered within its SE, which is 1 / ||P s||_W by Frisch-Waugh-Lovell.
  CHECK(theta_se_of(sig) == Approx(1.0 / 3.0).epsilon(1e-9));
  CHECK(std::abs(theta_of(sig) - theta) < 2 * theta_se_of(sig));  // one draw; coverage below
  CHECK(*d.strength == Approx(theta_of(sig) * 0.002).epsilon(1e-12));
  CHECK(*d.strength_se == Approx(0.002 / 3.0).epsilon(1e-9));
  // The calibration parameters come back too (in steps).
  const auto& cov = sig.augmented->covariance;
  CHECK(std::abs(sig.augmented->coefficients[0] - dp[0]) < 3 * std::sqrt(cov(0, 0)));
  CHECK(std::abs(sig.augmented->coefficients[1] - dp[1]) < 3 * std::sqrt(cov(1, 1)));
  // T is the chi^2 the candidate removes, and the AIC gain follows.
  CHECK(sig.augmented->chi_square == Approx(a.base.chi_square - *sig.t).epsilon(1e-9));
  CHECK(sig.augmented->aic == Approx(a.base.aic - *sig.t + 2.0).epsilon(1e-9));
  CHECK(sig.augmented->dof == 5);
  CHECK(std::pow(theta_of(sig) / theta_se_of(sig), 2) == Approx(*sig.t).epsilon(1e-9));
  // After the correction the residual is noise: chi^2 on 5 dof well inside its range.
  CHECK(*sig.augmented->p > 0.01);
  CHECK(d.verdict.find("'signature'") != std::string::npos);

  // Over many noise draws: the effect is found every time and the SE covers as it should.
  int found = 0, within_one_se = 0;
  const int draws = 2000;
  for (int i = 0; i < draws; ++i) {
    const auto [ai, di] = analyse(p, linear_problem::observe(p, dp, kSignature, theta, rng));
    if (di.chosen && *di.chosen == static_cast<std::size_t>(kSignature)) ++found;
    const auto& s = ai.candidates[kSignature];
    if (std::abs(theta_of(s) - theta) < theta_se_of(s)) ++within_one_se;
  }
  CHECK(found >= draws * 99 / 100);
  const double coverage = static_cast<double>(within_one_se) / draws;
  CHECK(coverage == Approx(0.6827).margin(0.035));  // 3.4 binomial SDs
}

TEST_CASE("with no hidden effect the residual is noise and false picks stay at alpha",
          "[discrepancy]") {
  const Problem p = linear_problem::make_problem();
  // A calibration that is clearly off (several noise SDs on the angles) still explains nothing.
  const Eigen::Vector2d dp(1.0, -1.5);
  std::mt19937_64 rng(7);
  const int draws = 4000;
  int gate = 0, false_pick = 0, orth_t = 0, sig_t = 0, raw_rejects = 0;
  const double q95 = gsl_cdf_chisq_Qinv(0.05, 1);
  for (int i = 0; i < draws; ++i) {
    const auto [a, d] = analyse(p, linear_problem::observe(p, dp, -1, 0.0, rng));
    if (*a.base.p < 0.05) ++gate;
    if (*a.p_at_root < 0.05) ++raw_rejects;
    if (d.chosen) ++false_pick;
    if (*a.candidates[kOrthogonal].t > q95) ++orth_t;
    if (*a.candidates[kSignature].t > q95) ++sig_t;
    if (i == 0) {
      CHECK((d.outcome == repose::discrepancy::Outcome::within_noise) == (*a.base.p >= 0.05));
    }
  }
  const double sd = std::sqrt(0.05 * 0.95 / draws);  // 0.0034
  // chi^2(n - 2) after refitting is calibrated: it rejects at alpha.
  CHECK(static_cast<double>(gate) / draws == Approx(0.05).margin(3.5 * sd));
  // T_k is chi^2(1) under "no effect k".
  CHECK(static_cast<double>(orth_t) / draws == Approx(0.05).margin(3.5 * sd));
  CHECK(static_cast<double>(sig_t) / draws == Approx(0.05).margin(3.5 * sd));
  // A pick needs the gate and a Bonferroni-significant T: at most alpha, in fact far less.
  CHECK(static_cast<double>(false_pick) / draws <= 0.05);
  CHECK(false_pick < gate);
  // Without the refit the calibration offset alone would look like a discrepancy.
  CHECK(static_cast<double>(raw_rejects) / draws > 0.9);
}

TEST_CASE("an effect that the calibration parameters mimic exactly is never picked",
          "[discrepancy]") {
  const Problem p = linear_problem::make_problem();
  const Eigen::VectorXd exact = 0.8 * p.calibration.col(0) + 1.3 * p.calibration.col(1);
  std::vector<CandidateSignature> candidates = {
      {"exact", exact}, {"huge_exact", 1e12 * exact}, p.candidates[kMimic]};
  std::mt19937_64 rng(5);
  // A large residual that no candidate can explain: the orthogonal direction, 6 noise SDs.
  const Eigen::VectorXd r = linear_problem::observe(p, {0.2, 0.1}, -1, 0.0, rng) +
                            2.0 * p.candidates[kOrthogonal].change + 4.0 * exact;
  const Attribution a = attribute(r, p.weights, p.calibration, candidates);
  const Decision d = decide(a, {0.1, 0.1, 0.5});
  CHECK(*a.base.p < 1e-6);
  for (const auto& c : a.candidates) {
    INFO(c.name);
    CHECK_FALSE(c.identifiable);
    CHECK_FALSE(c.augmented);
    CHECK(c.cosine > 0.99);
  }
  CHECK(a.candidates[0].unabsorbed_norm < 1e-12);
  CHECK(d.outcome == repose::discrepancy::Outcome::not_identifiable);
  CHECK_FALSE(d.chosen);
  CHECK(d.verdict.find("no candidate is identifiable") != std::string::npos);

  // With an identifiable candidate that does not fit, the residual is unexplained instead.
  candidates.push_back(p.candidates[kSignature]);
  const Attribution b = attribute(r, p.weights, p.calibration, candidates);
  const Decision e = decide(b, {0.1, 0.1, 0.5, 0.002});
  CHECK(b.candidates[3].identifiable);
  CHECK(*b.candidates[3].t < 4.0);  // the orthogonal residual is W-orthogonal to it
  CHECK(e.outcome == repose::discrepancy::Outcome::unexplained);
  CHECK(*e.candidate_threshold == Approx(0.05 / 4));
}

TEST_CASE("a residual that the calibration absorbs is within noise after the refit",
          "[discrepancy]") {
  const Problem p = linear_problem::make_problem();
  std::mt19937_64 rng(3);
  const Eigen::VectorXd r = linear_problem::observe(p, {-4.0, 6.0}, -1, 0.0, rng);
  const auto [a, d] = analyse(p, r);
  CHECK(*a.p_at_root < 1e-12);
  CHECK(a.base.chi_square < gsl_cdf_chisq_Qinv(0.001, 6));
  CHECK(a.base.coefficients[0] == Approx(-4.0).margin(3 * std::sqrt(a.base.covariance(0, 0))));
  CHECK(a.base.coefficients[1] == Approx(6.0).margin(3 * std::sqrt(a.base.covariance(1, 1))));
  // The base refit is the projection: chi^2 = r^T W P r.
  const Eigen::VectorXd pr = linear_problem::w_project_off(r, p.calibration, p.weights);
  CHECK(a.base.chi_square == Approx(pr.dot(p.weights * pr)).epsilon(1e-9));
  CHECK((a.base.corrected_residual - pr).norm() < 1e-9 * r.norm());
  CHECK(a.base.aic == Approx(a.base.chi_square + 4.0));
  if (*a.base.p >= 0.05) {
    CHECK(d.outcome == repose::discrepancy::Outcome::within_noise);
    CHECK(d.verdict.find("Residual within noise") == 0);
  }
}

TEST_CASE(
    "choosing in the box ranks the eligible by their fit held in the box, and only the "
    "eligible",
    "[discrepancy]") {
  // Made by hand: the rule's inputs, not a fit. "far" has the lower AIC, but only by taking
  // mu_s, mu_r out of the box; "near" fits better held in it; "weak" fits best in the box and
  // is not significant.
  Attribution a;
  a.observables = 8;
  a.base.dof = 6;
  a.base.p = 1e-6;
  a.base.aic = 100;
  const auto candidate = [](const char* name, double aic, double p) {
    CandidateScore c;
    c.name = name;
    c.identifiable = true;
    c.unabsorbed_norm = 3;
    c.t = 50;
    c.p = p;
    LinearFit f;
    f.coefficients = Eigen::Vector3d(1, -1, 2);
    f.covariance = 0.01 * Eigen::Matrix3d::Identity();
    f.chi_square = aic - 6;
    f.dof = 5;
    f.aic = aic;
    c.augmented = f;
    return c;
  };
  a.candidates = {candidate("far", 15, 1e-5), candidate("near", 20, 1e-5),
                  candidate("weak", 90, 0.5)};
  const std::vector<double> deltas = {0.1, 0.2, 0.3};
  const std::vector<std::optional<double>> in_box = {40.0, 14.0, 1.0};
  const Decision unbounded = decide(a, deltas, {}, in_box);
  CHECK(a.candidates[*unbounded.chosen].name == "far");
  DecisionOptions box;
  box.choose_in_box = true;
  const Decision held = decide(a, deltas, box, in_box);
  REQUIRE(held.chosen);
  CHECK(a.candidates[*held.chosen].name == "near");
  CHECK(*held.strength == Approx(2 * 0.2));  // the strength is still the unbounded fit's
  CHECK(held.verdict.find("held in the design box (chi2 14)") != std::string::npos);
  CHECK(unbounded.verdict.find("held in the design box") == std::string::npos);
  CHECK_THROWS_AS(decide(a, deltas, box), std::invalid_argument);
  CHECK_THROWS_AS(decide(a, deltas, box, {40.0, std::nullopt, 1.0}), std::invalid_argument);
}
