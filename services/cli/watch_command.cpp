// gbc watch: the robot-controller example. Subscribes to gbc/GraspResult, re-checks every grasp's
// force-closure certificate without trusting the planner, and prints the grasps.
//
// A controller author copies two things from this file: check_certificate() below (Eigen and the
// generated GraspResult type only, nothing of gbc's library), and the reader set-up in run_watch
// (a DataReader of "gbc/GraspResult", type "gbc::msg::GraspResult", RELIABLE, VOLATILE). The
// library's own gbc::verify_certificate is asked too, and both verdicts are printed: they must agree.
#include <unistd.h>

#include <Eigen/Dense>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "command_line.h"
#include "dds/stop_signal.h"
#include "dds/grasp_result_convert.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "exit_status.h"
#include "gbc/GraspResult.h"
#include "grasp/force_closure_certificate.h"
#include "grasp_result_json.h"
#include "subcommands.h"
#include "tool_participant.h"

namespace gbc::cli {

namespace {

// =============================================================================================
// The certificate check a controller copies: Eigen only, exactly as documented on
// ForceClosureCertificate in idl/GraspResult.idl.
// =============================================================================================

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct CertificateVerdict {
  bool ok = false;
  std::string why;              // empty when ok
  double hadamard_ratio = 0.0;  // |det B| / prod |b_i|
  double residual = 0.0;        // |B coefficients - gamma| / |gamma|
  double max_beta = 0.0;        // largest entry of a fresh solve of B beta = gamma
};

Eigen::Vector3d vec3(const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); }

// The wrench a WrenchRef names: edge j of contact i's linearised friction cone, or its normal
// wrench when edge == -1. Empty when the reference is not a wrench of this grasp.
std::optional<Vector6> certificate_wrench(const gbc::msg::GraspResult& result, const gbc::msg::WrenchRef& ref) {
  const gbc::msg::ForceClosureCertificate& cert = result.certificate();
  const double mu = cert.friction_coefficient();
  const int m = cert.cone_edges();
  if (ref.finger() >= result.contacts().size() || ref.edge() < -1 || ref.edge() >= m) return std::nullopt;
  const gbc::msg::Contact& contact = result.contacts()[ref.finger()];
  Eigen::Vector3d n = vec3(contact.normal());  // outward unit normal
  if (!(n.norm() > 1e-12)) return std::nullopt;
  n.normalize();
  Eigen::Vector3d l;  // unit force direction, into the object
  if (ref.edge() == -1) {
    l = -n;
  } else {
    int k = 0;  // the axis e_k of the smallest |n_k| (first on ties)
    for (int i = 1; i < 3; ++i) {
      if (std::abs(n(i)) < std::abs(n(k))) k = i;
    }
    const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::Unit(k)).normalized();
    const Eigen::Vector3d t2 = n.cross(t1);
    const double t = 2.0 * 3.14159265358979323846 * ref.edge() / m;
    l = (-n + mu * (std::cos(t) * t1 + std::sin(t) * t2)).normalized();
  }
  const Eigen::Vector3d r = vec3(contact.position()) - vec3(cert.center_of_mass());
  Eigen::Vector3d torque = r.cross(l);
  if (cert.torque_scale() > 0) torque /= cert.torque_scale();
  Vector6 w;
  w << l, torque;
  return w;
}

// Force closure of the result's contacts, proven by its certificate (thesis prop. 21): B (the six
// basis wrenches) has rank 6, gamma = B * coefficients, and the unique beta with B beta = gamma is
// strictly negative, so {gamma, b_1..b_6} positively span R^6.
CertificateVerdict check_certificate(const gbc::msg::GraspResult& result) {
  CertificateVerdict v;
  const gbc::msg::ForceClosureCertificate& cert = result.certificate();
  if (!cert.force_closure()) {
    v.why = "no certificate";
    return v;
  }
  if (!(cert.friction_coefficient() > 0) || cert.cone_edges() < 3 || !(cert.torque_scale() >= 0) ||
      !vec3(cert.center_of_mass()).allFinite()) {
    v.why = "invalid friction, cone edges, torque scale or centre of mass";
    return v;
  }
  Matrix6 b;
  double norm_product = 1.0;
  for (int i = 0; i < 6; ++i) {
    const std::optional<Vector6> w = certificate_wrench(result, cert.basis()[static_cast<std::size_t>(i)]);
    if (!w || !w->allFinite()) {
      v.why = "basis wrench " + std::to_string(i) + " is not a wrench of this grasp";
      return v;
    }
    b.col(i) = *w;
    norm_product *= w->norm();
  }
  const std::optional<Vector6> gamma = certificate_wrench(result, cert.gamma());
  if (!gamma || !gamma->allFinite()) {
    v.why = "gamma is not a wrench of this grasp";
    return v;
  }
  Vector6 coefficients;
  for (int i = 0; i < 6; ++i) coefficients(i) = cert.coefficients()[static_cast<std::size_t>(i)];

  const Eigen::PartialPivLU<Matrix6> lu(b);
  v.hadamard_ratio = norm_product > 0 ? std::abs(lu.determinant()) / norm_product : 0.0;
  if (!(v.hadamard_ratio > 1e-9)) {
    v.why = "B is not of rank 6 (|det B| / prod |b_i| = " + std::to_string(v.hadamard_ratio) + ")";
    return v;
  }
  v.residual = (b * coefficients - *gamma).norm() / gamma->norm();
  if (!(v.residual <= 1e-6)) {
    v.why = "B * coefficients != gamma (relative residual " + std::to_string(v.residual) + ")";
    return v;
  }
  const Vector6 beta = lu.solve(*gamma);
  v.max_beta = beta.maxCoeff();
  if (!(v.max_beta < 0)) {
    v.why = "a coefficient of B^-1 gamma is not negative (max " + std::to_string(v.max_beta) + ")";
    return v;
  }
  v.ok = true;
  return v;
}

// =============================================================================================
// The cross-check with gbc's library (what the planner itself ran before publishing).
// =============================================================================================

CertificateVerdict library_check(const gbc::msg::GraspResult& result) {
  CertificateVerdict v;
  if (!result.certificate().force_closure()) {
    v.why = "no certificate";
    return v;
  }
  try {
    const CertificateCheck check = verify_certificate(
        dds::contacts_from(result), vec3(result.certificate().center_of_mass()),
        dds::wrench_options_from(result.certificate()), dds::certificate_from(result.certificate()));
    v.ok = check.valid;
    v.why = check.reason;
    v.hadamard_ratio = check.hadamard_ratio;
    v.residual = check.residual;
    v.max_beta = check.max_coefficient;
  } catch (const std::invalid_argument& e) {
    v.why = e.what();
  }
  return v;
}

std::string vtext(const std::array<double, 3>& v, const char* format) {
  std::string out = "(";
  for (int k = 0; k < 3; ++k) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, format, v[static_cast<std::size_t>(k)]);
    out += buffer;
    out += k < 2 ? ", " : ")";
  }
  return out;
}

std::string verdict_text(const CertificateVerdict& v) {
  char text[160];
  if (v.ok) {
    std::snprintf(text, sizeof text, "verified (|det B|/prod|b_i| %.3g, residual %.2g, max beta %.3g)",
                  v.hadamard_ratio, v.residual, v.max_beta);
    return text;
  }
  return "FAILED: " + v.why;
}

void print_block(const gbc::msg::GraspResult& r, const CertificateVerdict& own, const CertificateVerdict& library,
                 bool duplicate) {
  std::cout << "request " << r.request_id().to_string() << "  object '" << r.object_id() << "'  status "
            << dds::to_string(r.status());
  if (r.status() != gbc::msg::STATUS_OK) {
    std::cout << " (" << dds::to_string(r.failed_stage()) << ": " << r.reason() << ")";
  }
  if (duplicate) std::cout << "  DUPLICATE result for this request";
  std::cout << "\n  " << r.message() << "\n";
  if (r.status() == gbc::msg::STATUS_OK) {
    std::printf("  %6s  %-36s %s\n", "finger", "position (m)", "outward normal");
    for (std::size_t i = 0; i < r.contacts().size(); ++i) {
      const gbc::msg::Contact& c = r.contacts()[i];
      std::printf("  %6zu  %-36s %s\n", i, vtext(c.position(), "%.5f").c_str(), vtext(c.normal(), "%.3f").c_str());
    }
    std::printf("  quality: Ferrari-Canny %.6g, basis quality %.6g\n", r.quality().ferrari_canny(),
                r.quality().basis_quality());
    std::cout << "  certificate, this controller's check: " << verdict_text(own) << "\n"
              << "  certificate, gbc::verify_certificate: " << verdict_text(library) << "\n";
  }
  std::cout << std::flush;
}

}  // namespace

int run_watch(const std::vector<std::string>& args) {
  CommandLine cmd(
      "gbc watch [--domain N] [--count K] [--timeout S] [--json] [--qos FILE.xml]",
      "A robot-controller example: subscribes to gbc/GraspResult and prints one block per result (request id, "
      "object, status, message; for OK results the contacts in metres with their outward normals, the quality, "
      "and whether the force-closure certificate verifies). Every certificate is re-checked twice from the "
      "contacts alone: by the small self-contained Eigen check in this command's source (what a controller "
      "copies: the 7 wrenches recomputed as idl/GraspResult.idl documents, rank of B by |det B| / prod |b_i| > "
      "1e-9, B * coefficients = gamma to 1e-6 relative, B beta = gamma solved afresh with every beta < 0) and by "
      "the library's gbc::verify_certificate. With --json, one JSON document per result and line (the document "
      "gbc submit --json prints, plus \"watch\": {verified, reason, library_verified, library_reason, "
      "duplicate}). Results are only those published while watching (GraspResult is VOLATILE).\n\n"
      "exit status: 0 --count results arrived (without --count: stopped by --timeout or SIGINT) and every OK "
      "result verified; " +
          std::to_string(kExitUnverified) + " an OK result whose certificate failed either check; " +
          std::to_string(kExitTimeout) + " --timeout passed before --count results arrived; 1 DDS could not be " +
          "joined, internal error; 2 usage error. SIGINT / SIGTERM stop it like --timeout without --count.");
  add_participant_options(cmd);
  cmd.add_option("--count", "K", "stop after K results (0: no limit)", "0");
  cmd.add_option("--timeout", "S", "stop after S seconds (0: no limit)", "0");
  cmd.add_flag("--json", "one JSON document per result and line");
  cmd.set_positional_count(0, 0);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  const dds::ParticipantOptions po = participant_options(cmd, "watch");
  const int domain = po.domain;
  const long long count = cmd.integer_option("--count");
  if (count < 0) throw UsageError("--count must be >= 0, got " + cmd.option("--count"));
  const double timeout_s = cmd.number_option("--timeout");
  if (!(timeout_s >= 0) || !std::isfinite(timeout_s)) throw UsageError("--timeout must be >= 0 s, got " + cmd.option("--timeout"));
  const bool json = cmd.flag("--json");

  // The controller's reader: every result, taken as it arrives, handed to the main thread.
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<gbc::msg::GraspResult> queue;
  dds::TakingListener<gbc::msg::GraspResult> listener([&](gbc::msg::GraspResult&& r, const eprosima::fastdds::dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    queue.push_back(std::move(r));
    arrived.notify_one();
  });
  std::unique_ptr<dds::Participant> participant;  // declared after the listener: deleted first
  try {
    participant = std::make_unique<dds::Participant>(po);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc watch: " << e.what() << "\n";
    return kExitInternalError;
  }

  dds::install_stop_signals();
  participant->create_reader(dds::Topic::kGraspResult, &listener);
  std::cerr << "gbc watch: waiting for gbc/GraspResult on domain " << domain << "\n";

  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  long long seen = 0, ok = 0, unverified = 0;
  std::set<std::string> ids;
  bool timed_out = false;
  while (count == 0 || seen < count) {
    std::optional<gbc::msg::GraspResult> result;
    {
      std::unique_lock<std::mutex> lock(mutex);
      arrived.wait_for(lock, std::chrono::milliseconds(50), [&] { return !queue.empty(); });
      if (!queue.empty()) {
        result = std::move(queue.front());
        queue.pop_front();
      }
    }
    if (!result) {
      if (dds::stop_signalled()) break;
      if (timeout_s > 0 && Clock::now() >= until) {
        timed_out = true;
        break;
      }
      continue;
    }
    ++seen;
    const gbc::msg::GraspResult& r = *result;
    const bool duplicate = !ids.insert(r.request_id().to_string()).second;
    CertificateVerdict own, library;
    if (r.status() == gbc::msg::STATUS_OK) {
      ++ok;
      own = check_certificate(r);
      library = library_check(r);
      if (!own.ok || !library.ok) ++unverified;
    }
    if (json) {
      nlohmann::json j = grasp_result_json(r);
      j["watch"] = {{"verified", r.status() == gbc::msg::STATUS_OK ? nlohmann::json(own.ok) : nlohmann::json(nullptr)},
                    {"reason", own.why},
                    {"library_verified", r.status() == gbc::msg::STATUS_OK ? nlohmann::json(library.ok) : nlohmann::json(nullptr)},
                    {"library_reason", library.why},
                    {"duplicate", duplicate}};
      std::cout << j.dump() << std::endl;
    } else {
      print_block(r, own, library, duplicate);
    }
  }
  participant.reset();  // no listener call after this

  std::cerr << "gbc watch: " << seen << " results (" << ok << " OK, " << unverified << " not verified)";
  if (timed_out && count > 0) std::cerr << "; timed out after " << timeout_s << " s waiting for " << count;
  std::cerr << "\n";
  if (unverified > 0) return kExitUnverified;
  if (timed_out && count > 0 && seen < count) return kExitTimeout;
  return kExitOk;
}

}  // namespace gbc::cli
