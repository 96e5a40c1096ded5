#include "dds/participant_security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/objects.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace gbc::dds {

namespace fs = std::filesystem;

namespace {

// Owners of OpenSSL objects.
struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StackFree {
  void operator()(STACK_OF(X509) * s) const { sk_X509_free(s); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Store = std::unique_ptr<X509_STORE, StoreFree>;

// The reason of the last OpenSSL error (and clears the queue), or "" when there is none.
std::string openssl_reason() {
  std::string reason;
  unsigned long code = 0;
  while ((code = ERR_get_error()) != 0) {
    char text[256];
    ERR_error_string_n(code, text, sizeof text);
    const char* lib_reason = ERR_reason_error_string(code);
    reason = lib_reason != nullptr ? lib_reason : text;
  }
  return reason;
}

// "" when `path` is a readable regular file, else why not.
std::string unreadable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return path + " does not exist (deploy/security/make-identities.sh makes it)";
  if (!fs::is_regular_file(path, ec)) return path + " is not a regular file";
  std::ifstream in(path);
  if (!in) return path + " is not readable: " + std::strerror(errno);
  return "";
}

std::string iso_time(const ASN1_TIME* t) {
  std::tm tm{};
  if (t == nullptr || ASN1_TIME_to_tm(t, &tm) != 1) return "?";
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string validity_of(X509* cert) {
  return "valid " + iso_time(X509_get0_notBefore(cert)) + " .. " + iso_time(X509_get0_notAfter(cert));
}

// The certificate in a PEM file; nullptr with a problem added when it is not one.
Cert read_certificate(const std::string& path, std::vector<std::string>& problems) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  Cert cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) problems.push_back(path + " is not a PEM certificate (" + openssl_reason() + ")");
  return cert;
}

// "" when Fast DDS 2.9 can use the certificate's signature algorithm (it knows ECDSA and RSA with
// SHA-256 only), else why not.
std::string unusable_signature(X509* cert, const std::string& path) {
  const int nid = X509_get_signature_nid(cert);
  if (nid == NID_ecdsa_with_SHA256 || nid == NID_sha256WithRSAEncryption) return "";
  return path + " is signed with " + (nid == NID_undef ? std::string("an unknown algorithm") : OBJ_nid2ln(nid)) +
         "; Fast DDS 2.9 accepts only ecdsa-with-SHA256 and sha256WithRSAEncryption (make-identities.sh uses the first)";
}

// Refuses to prompt for a passphrase: the services run unattended.
int no_passphrase(char*, int, int, void*) { return 0; }

std::string subject_of(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  BUF_MEM* mem = nullptr;
  BIO_get_mem_ptr(bio.get(), &mem);
  return mem != nullptr ? std::string(mem->data, mem->length) : std::string();
}

// The attribute-value pairs of an RFC 2253 name, trimmed and sorted ("CN=a, O=b" == "O=b,CN=a"),
// as Fast DDS compares a grant's subject_name with the certificate's subject.
std::vector<std::pair<std::string, std::string>> name_parts(const std::string& name) {
  std::vector<std::string> fields(1);
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '\\' && i + 1 < name.size()) {
      fields.back() += name[i + 1];
      ++i;
    } else if (name[i] == ',') {
      fields.emplace_back();
    } else if (name[i] != '"') {
      fields.back() += name[i];
    }
  }
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::vector<std::pair<std::string, std::string>> parts;
  for (const std::string& f : fields) {
    const auto eq = f.find('=');
    if (eq == std::string::npos) parts.emplace_back(trim(f), "");
    else parts.emplace_back(trim(f.substr(0, eq)), trim(f.substr(eq + 1)));
  }
  std::sort(parts.begin(), parts.end());
  return parts;
}

// Verifies an S/MIME document signed by `ca` (only by it: certificates inside the document are
// ignored, as Fast DDS does) and returns its content; nullopt with a problem added otherwise.
std::optional<std::string> signed_content(const std::string& path, X509* ca, const std::string& ca_path,
                                          std::time_t now, std::vector<std::string>& problems) {
  Bio in(BIO_new_file(path.c_str(), "r"));
  BIO* indata_raw = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(in ? SMIME_read_PKCS7(in.get(), &indata_raw) : nullptr);
  Bio indata(indata_raw);
  if (!p7) {
    problems.push_back(path + " is not an S/MIME signed document (" + openssl_reason() + ")");
    return std::nullopt;
  }
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  X509_VERIFY_PARAM_set_time(X509_STORE_get0_param(store.get()), now);
  std::unique_ptr<STACK_OF(X509), StackFree> signers(sk_X509_new_null());
  sk_X509_push(signers.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), signers.get(), store.get(), indata.get(), out.get(), PKCS7_TEXT | PKCS7_NOINTERN) != 1) {
    problems.push_back(path + ": its signature does not verify against " + ca_path +
                       " (the document was changed after signing, or signed by another CA; re-sign it with "
                       "deploy/security/make-identities.sh): " + openssl_reason());
    return std::nullopt;
  }
  BUF_MEM* mem = nullptr;
  BIO_get_mem_ptr(out.get(), &mem);
  return mem != nullptr ? std::string(mem->data, mem->length) : std::string();
}

const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name) {
  return e != nullptr ? e->FirstChildElement(name) : nullptr;
}

std::string text_of(const tinyxml2::XMLElement* e) {
  return e != nullptr && e->GetText() != nullptr ? e->GetText() : "";
}

// Whether a <domains> element (<id>N</id>, <id_range><min>A</min><max>B</max></id_range>) holds `domain`.
bool covers(const tinyxml2::XMLElement* domains, int domain) {
  if (domains == nullptr) return false;
  for (const auto* id = domains->FirstChildElement("id"); id != nullptr; id = id->NextSiblingElement("id")) {
    if (text_of(id) == std::to_string(domain)) return true;
  }
  for (const auto* r = domains->FirstChildElement("id_range"); r != nullptr; r = r->NextSiblingElement("id_range")) {
    const std::string min_text = text_of(child(r, "min")), max_text = text_of(child(r, "max"));
    try {
      const long min = min_text.empty() ? 0 : std::stol(min_text);
      const long max = max_text.empty() ? 0x7fffffff : std::stol(max_text);
      if (domain >= min && domain <= max) return true;
    } catch (const std::exception&) {
      // a malformed range covers nothing
    }
  }
  return false;
}

// A grant date as Fast DDS 2.9 reads it ("%Y-%m-%dT%H:%M:%S", local time through mktime).
std::optional<std::time_t> grant_time(const std::string& text) {
  std::tm tm;
  std::memset(&tm, 0, sizeof tm);
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return std::nullopt;
  return std::mktime(&tm);
}

void check_governance(const std::string& path, const std::string& xml, int domain, std::vector<std::string>& problems) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    problems.push_back(path + ": the signed governance is not well-formed XML (" + doc.ErrorStr() + ")");
    return;
  }
  const auto* rules = child(doc.RootElement(), "domain_access_rules");
  if (rules == nullptr) {
    problems.push_back(path + ": no <dds><domain_access_rules> in the governance");
    return;
  }
  for (const auto* r = rules->FirstChildElement("domain_rule"); r != nullptr; r = r->NextSiblingElement("domain_rule")) {
    if (covers(child(r, "domains"), domain)) return;
  }
  problems.push_back(path + ": no domain_rule of the governance covers DDS domain " + std::to_string(domain));
}

void check_permissions(const std::string& path, const std::string& xml, const std::string& subject,
                       const std::string& cert_path, int domain, std::time_t now, std::vector<std::string>& problems) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    problems.push_back(path + ": the signed permissions are not well-formed XML (" + doc.ErrorStr() + ")");
    return;
  }
  const auto* permissions = child(doc.RootElement(), "permissions");
  if (permissions == nullptr) {
    problems.push_back(path + ": no <dds><permissions> in the document");
    return;
  }
  const auto wanted = name_parts(subject);
  std::string others;
  for (const auto* g = permissions->FirstChildElement("grant"); g != nullptr; g = g->NextSiblingElement("grant")) {
    const std::string name = text_of(child(g, "subject_name"));
    if (name_parts(name) != wanted) {
      others += (others.empty() ? "" : ", ") + std::string("'") + name + "'";
      continue;
    }
    const auto* validity = child(g, "validity");
    const std::string before_text = text_of(child(validity, "not_before")), after_text = text_of(child(validity, "not_after"));
    const auto before = grant_time(before_text), after = grant_time(after_text);
    const std::string grant = path + ": the grant for " + subject;
    if (!before || !after) {
      problems.push_back(grant + " has no readable <validity> (not_before '" + before_text + "', not_after '" +
                         after_text + "', expected YYYY-MM-DDTHH:MM:SS)");
    } else if (now > *after) {
      problems.push_back(grant + " expired on " + after_text + " (valid " + before_text + " .. " + after_text +
                         "); make new permissions with deploy/security/make-identities.sh");
    } else if (now < *before) {
      problems.push_back(grant + " is not valid before " + before_text + " (valid " + before_text + " .. " +
                         after_text + ")");
    }
    bool allows_domain = false;
    for (const auto* r = g->FirstChildElement("allow_rule"); r != nullptr; r = r->NextSiblingElement("allow_rule")) {
      if (covers(child(r, "domains"), domain)) allows_domain = true;
    }
    if (!allows_domain) problems.push_back(grant + " allows nothing on DDS domain " + std::to_string(domain));
    return;
  }
  problems.push_back(path + " has no grant for the subject '" + subject + "' of " + cert_path +
                     (others.empty() ? std::string(" (it has no grant at all)") : " (its grants are for " + others + ")"));
}

bool valid_identity(const std::string& identity) {
  if (identity.empty()) return false;
  return std::all_of(identity.begin(), identity.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

}  // namespace

SecurityFiles security_files(const SecurityOptions& options) {
  if (options.dir.empty()) throw std::invalid_argument("DDS Security: no directory given (--secure DIR)");
  if (!valid_identity(options.identity)) {
    throw std::invalid_argument("DDS Security: the identity '" + options.identity +
                                "' is not a name of [a-z0-9_-] (segmenter, fitter, classifier, planner, tools, "
                                "controller, ...)");
  }
  const fs::path dir(options.dir), own = dir / options.identity;
  SecurityFiles f;
  f.ca = (dir / "ca.pem").string();
  f.governance = (dir / "governance.p7s").string();
  f.certificate = (own / "cert.pem").string();
  f.private_key = (own / "key.pem").string();
  f.permissions = (own / "permissions.p7s").string();
  return f;
}

SecurityCheck check_security_files(const SecurityOptions& options, int domain, std::time_t now) {
  SecurityCheck check;
  check.files = security_files(options);
  const SecurityFiles& f = check.files;
  auto& problems = check.problems;
  std::error_code ec;
  if (!fs::is_directory(options.dir, ec)) {
    problems.push_back("the --secure directory " + options.dir + " does not exist or is not a directory");
    return check;
  }
  if (!fs::is_directory(fs::path(options.dir) / options.identity, ec)) {
    problems.push_back("the --secure directory " + options.dir + " has no identity '" + options.identity +
                       "' (no directory " + (fs::path(options.dir) / options.identity).string() + ")");
    return check;
  }
  bool readable = true;
  for (const std::string* path : {&f.ca, &f.governance, &f.certificate, &f.private_key, &f.permissions}) {
    const std::string why = unreadable(*path);
    if (!why.empty()) {
      problems.push_back(why);
      readable = false;
    }
  }
  if (!readable) return check;

  ERR_clear_error();
  const Cert ca = read_certificate(f.ca, problems);
  const Cert cert = read_certificate(f.certificate, problems);
  for (const auto* c : {&ca, &cert}) {
    if (*c) {
      const std::string why = unusable_signature(c->get(), c == &ca ? f.ca : f.certificate);
      if (!why.empty()) problems.push_back(why);
    }
  }
  if (ca) {
    if (X509_cmp_time(X509_get0_notAfter(ca.get()), &now) < 0) {
      problems.push_back(f.ca + ": the CA certificate expired (" + validity_of(ca.get()) + ")");
    } else if (X509_cmp_time(X509_get0_notBefore(ca.get()), &now) > 0) {
      problems.push_back(f.ca + ": the CA certificate is not valid yet (" + validity_of(ca.get()) + ")");
    }
  }
  if (cert) {
    check.subject = subject_of(cert.get());
    if (X509_cmp_time(X509_get0_notAfter(cert.get()), &now) < 0) {
      problems.push_back(f.certificate + ": the certificate of " + check.subject + " expired (" +
                         validity_of(cert.get()) + "); make a new one with deploy/security/make-identities.sh");
    } else if (X509_cmp_time(X509_get0_notBefore(cert.get()), &now) > 0) {
      problems.push_back(f.certificate + ": the certificate of " + check.subject + " is not valid yet (" +
                         validity_of(cert.get()) + ")");
    } else if (ca) {
      Store store(X509_STORE_new());
      X509_STORE_add_cert(store.get(), ca.get());
      std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
      X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
      X509_STORE_CTX_set_time(ctx.get(), 0, now);
      if (X509_verify_cert(ctx.get()) != 1) {
        problems.push_back(f.certificate + " does not verify against the CA " + f.ca + ": " +
                           X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
      }
    }
  }
  {
    Bio bio(BIO_new_file(f.private_key.c_str(), "r"));
    const Key key(bio ? PEM_read_bio_PrivateKey(bio.get(), nullptr, no_passphrase, nullptr) : nullptr);
    if (!key) {
      problems.push_back(f.private_key + " is not an unencrypted PEM private key (" + openssl_reason() + ")");
    } else if (cert && X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      problems.push_back(f.private_key + " is not the private key of " + f.certificate);
    }
  }
  if (ca) {
    if (const auto xml = signed_content(f.governance, ca.get(), f.ca, now, problems)) {
      check_governance(f.governance, *xml, domain, problems);
    }
    if (const auto xml = signed_content(f.permissions, ca.get(), f.ca, now, problems)) {
      if (cert) check_permissions(f.permissions, *xml, check.subject, f.certificate, domain, now, problems);
    }
  }
  ERR_clear_error();
  return check;
}

eprosima::fastrtps::rtps::PropertyPolicy security_properties(const SecurityOptions& options, int domain) {
  const SecurityCheck check = check_security_files(options, domain);
  if (!check.ok()) {
    std::string text = "the DDS Security files of identity '" + options.identity + "' in " + options.dir +
                       " cannot be used:";
    for (const std::string& p : check.problems) text += "\n  - " + p;
    throw std::runtime_error(text);
  }
  const auto uri = [](const std::string& path) { return "file://" + fs::absolute(path).lexically_normal().string(); };
  const SecurityFiles& f = check.files;
  eprosima::fastrtps::rtps::PropertyPolicy policy;
  auto& p = policy.properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return policy;
}

}  // namespace gbc::dds
