// helix-analyze validate: the configuration's linear models against a reference set (validation.hpp,
// docs/validation.md): per reference airspeed every derivative of A and B side by side with the ratio and
// sign, the eigenvalues paired by mode, and a summary. Exit 0 when every point trimmed, 1 when one did not or
// an input file is bad or an output cannot be written, 2 on usage.
#include "commands.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/analysis/plot.hpp"
#include "helix/analysis/report.hpp"
#include "helix/analysis/validation.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace helix::analyze {
namespace {

std::string complex_text(std::complex<double> z) {
  char b[64];
  std::snprintf(b, sizeof b, "%8.3f %c %.3fi", z.real(), z.imag() < 0 ? '-' : '+', std::abs(z.imag()));
  return b;
}

void print_point(const analysis::ValidationPoint& p) {
  std::printf("\n== %g kt ==\n", p.airspeed_kt);
  if (!p.converged) {
    std::printf("trim did not converge: %s\n", p.message.c_str());
    return;
  }
  std::printf("trim: theta %.2f deg, phi %.2f deg, power %.0f kW (shaft %.0f kW)\n", p.trim.theta_rad * 180.0 / M_PI,
              p.trim.phi_rad * 180.0 / M_PI, p.trim.outputs.power_W / 1e3, p.trim.outputs.shaft_power_W / 1e3);
  std::printf("%-18s %12s %12s %8s %5s\n", "derivative", "helix", "reference", "ratio", "sign");
  for (const analysis::DerivativeComparison& d : p.derivatives) {
    if (d.helix == 0.0 && d.reference == 0.0) continue;
    const char* key = d.key ? (d.agrees() ? "   key: agrees" : "   key: DIFFERS") : "";
    if (d.reference == 0.0) {  // a term the reference model leaves out: nothing to compare with
      std::printf("%-18s %12.5g %12.5g %8s %5s%s\n", d.name.c_str(), d.helix, d.reference, "-", "-", key);
    } else {
      std::printf("%-18s %12.5g %12.5g %8.3f %5s%s\n", d.name.c_str(), d.helix, d.reference, d.ratio(),
                  d.same_sign() ? "yes" : "NO", key);
    }
  }
  std::printf("%-26s %-24s %-24s %s\n", "mode", "helix", "reference", "matched");
  for (const analysis::ModePair& m : p.modes) {
    std::printf("%-26s %-24s %-24s %s\n", m.mode.c_str(), complex_text(m.helix).c_str(),
                complex_text(m.reference).c_str(), m.matched ? "yes" : "NO");
  }
  bool heading = false;
  for (const analysis::ModePair& m : p.modes) {
    if (m.matched || m.closest_substitutions.empty()) continue;
    if (!heading) {
      std::printf("unmatched modes with one reference derivative in Helix's A (the %d closest; distance from "
                  "the reference):\n", analysis::kSubstitutionsShown);
      heading = true;
    }
    std::printf("  %-24s %-24s %.3f\n", m.mode.c_str(), complex_text(m.helix).c_str(), std::abs(m.helix - m.reference));
    for (const analysis::Substitution& s : m.closest_substitutions) {
      std::printf("    with %-17s %-24s %.3f\n", s.derivative.c_str(), complex_text(s.helix).c_str(), s.distance);
    }
  }
  std::printf("summary %g kt: %d/%d key derivatives within %.0f %% with the right sign, %d/%d modes matched\n",
              p.airspeed_kt, p.key_agree, p.key_total, 100.0 * analysis::kKeyDerivativeTolerance, p.modes_matched,
              p.modes_total);
}

nlohmann::json point_json(const model::Model& m, const analysis::ValidationPoint& p) {
  nlohmann::json j;
  j["airspeed_kt"] = p.airspeed_kt;
  j["converged"] = p.converged;
  if (!p.converged) {
    j["message"] = p.message;
    return j;
  }
  j["trim"] = analysis::trim_to_json(m, p.trim);
  for (const analysis::DerivativeComparison& d : p.derivatives) {
    // A zero reference (a term the reference model leaves out) has no ratio and no sign to compare: null.
    const bool compared = d.reference != 0.0;
    j["derivatives"].push_back({{"name", d.name}, {"helix", d.helix}, {"reference", d.reference},
                                {"ratio", compared ? nlohmann::json(d.ratio()) : nlohmann::json()},
                                {"same_sign", compared ? nlohmann::json(d.same_sign()) : nlohmann::json()},
                                {"key", d.key}, {"agrees", d.agrees()}});
  }
  for (const analysis::ModePair& mp : p.modes) {
    nlohmann::json mode = {{"mode", mp.mode}, {"helix", {mp.helix.real(), mp.helix.imag()}},
                           {"reference", {mp.reference.real(), mp.reference.imag()}}, {"matched", mp.matched}};
    if (!mp.matched) {
      mode["closest_substitutions"] = nlohmann::json::array();
      for (const analysis::Substitution& s : mp.closest_substitutions) {
        mode["closest_substitutions"].push_back(
            {{"derivative", s.derivative}, {"helix", {s.helix.real(), s.helix.imag()}}, {"distance", s.distance}});
      }
    }
    j["modes"].push_back(mode);
  }
  j["summary"] = {{"key_agree", p.key_agree}, {"key_total", p.key_total}, {"modes_matched", p.modes_matched},
                  {"modes_total", p.modes_total}};
  return j;
}

// One eigenvalue map per airspeed: Helix's and the reference's eigenvalues.
bool write_plot(const std::string& file, const analysis::ReferenceSet& ref,
                const std::vector<analysis::ValidationPoint>& points, std::string* error) {
  std::vector<analysis::Panel> panels;
  for (const analysis::ValidationPoint& p : points) {
    analysis::Panel panel;
    std::ostringstream title;
    title << p.airspeed_kt << " kt";
    panel.title = title.str();
    panel.x_label = "real part (1/s)";
    panel.y_label = "imaginary part (rad/s)";
    panel.lines = false;
    analysis::Series h{"Helix", {}, {}, {}}, r{"reference", {}, {}, {}};
    Eigen::EigenSolver<analysis::MatX> es(p.reference->A, false);
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
      r.x.push_back(es.eigenvalues()[i].real());
      r.y.push_back(es.eigenvalues()[i].imag());
    }
    if (p.converged) {
      Eigen::EigenSolver<analysis::MatX> eh(p.A, false);
      for (Eigen::Index i = 0; i < eh.eigenvalues().size(); ++i) {
        h.x.push_back(eh.eigenvalues()[i].real());
        h.y.push_back(eh.eigenvalues()[i].imag());
      }
    }
    panel.series = {h, r};
    panels.push_back(panel);
  }
  const int columns = points.size() > 2 ? 2 : static_cast<int>(points.size());
  return analysis::plot_png(file, "eigenvalues: Helix and " + (ref.source.empty() ? ref.file : std::string("reference")),
                            panels, std::max(columns, 1), error);
}

}  // namespace

int run_validate(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description d("validate options");
  analysis::cli::add_config_options(d);
  d.add_options()("reference", po::value<std::string>(), "reference linear models (JSON, docs/validation.md)")(
      "json", "print the comparison as JSON")("plot", po::value<std::string>(), "write the eigenvalue maps as PNG");
  po::variables_map vm;
  if (int rc = analysis::cli::parse(argc, argv, d, vm, "validate", "--config FILE --reference R.json [--json] [--plot P.png]");
      rc >= 0)
    return rc;
  if (!vm.count("reference")) {
    std::fprintf(stderr, "helix-analyze validate: --reference: missing (a reference JSON file)\n");
    return 2;
  }
  try {
    analysis::cli::check_outputs(vm, {"plot"});  // before any trim
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze validate: %s\n", e.what());
    return 2;
  }
  analysis::ReferenceSet ref;
  try {
    ref = analysis::read_reference(vm["reference"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const std::optional<model::Model> m = analysis::cli::load_model(vm);
  if (!m) return 1;
  std::vector<analysis::ValidationPoint> points;
  try {
    for (std::size_t i = 0; i < ref.models.size(); ++i) points.push_back(analysis::validate_point(*m, ref, i));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze validate: %s\n", e.what());
    return 1;
  }
  int key_agree = 0, key_total = 0, modes_matched = 0, modes_total = 0;
  bool all_converged = true;
  for (const analysis::ValidationPoint& p : points) {
    key_agree += p.key_agree, key_total += p.key_total;
    modes_matched += p.modes_matched, modes_total += p.modes_total;
    all_converged &= p.converged;
  }
  if (vm.count("json")) {
    nlohmann::json j;
    j["config"] = vm["config"].as<std::string>();
    j["reference"] = ref.file;
    j["source"] = ref.source;
    for (const analysis::ValidationPoint& p : points) j["points"].push_back(point_json(*m, p));
    j["summary"] = {{"key_agree", key_agree}, {"key_total", key_total}, {"modes_matched", modes_matched},
                    {"modes_total", modes_total}, {"key_tolerance", analysis::kKeyDerivativeTolerance}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s against %s\n%s\n", vm["config"].as<std::string>().c_str(), ref.file.c_str(), ref.source.c_str());
    for (const analysis::ValidationPoint& p : points) print_point(p);
    std::printf("\ntotal: %d/%d key derivatives within %.0f %% with the right sign, %d/%d modes matched\n", key_agree,
                key_total, 100.0 * analysis::kKeyDerivativeTolerance, modes_matched, modes_total);
  }
  if (vm.count("plot")) {
    std::string error;
    if (!write_plot(vm["plot"].as<std::string>(), ref, points, &error)) {
      std::fprintf(stderr, "helix-analyze validate: --plot: %s\n", error.c_str());
      return 1;
    }
    std::fprintf(stderr, "helix-analyze validate: wrote %s\n", vm["plot"].as<std::string>().c_str());
  }
  return all_converged ? 0 : 1;
}

}  // namespace helix::analyze
