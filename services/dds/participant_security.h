#pragma once

// DDS Security of a gbc participant: the Fast DDS builtin plugins (PKI-DH authentication,
// Access-Permissions, AES-GCM-GMAC) with the files deploy/security/make-identities.sh makes,
// and a check of those files before Fast DDS reads them (Fast DDS only says that participant
// creation failed; this says which file and why).

#include <fastrtps/rtps/attributes/PropertyPolicy.h>

#include <ctime>
#include <string>
#include <vector>

namespace gbc::dds {

/// What a secured participant does about a peer whose PKI-DH handshake stalled (Fast DDS 2.9.1
/// never completes about 2 % of the handshakes between participants that start together, and
/// never retries them; see handshake_watch.h).
enum class HandshakeStallAction {
  kWarn,            ///< one warning on stderr per stalled peer
  kRestartProcess,  ///< the warning, then the process executes itself again (same arguments and
                    ///< environment, same pid): every handshake starts afresh. At most
                    ///< kMaxHandshakeRestarts times in a row (counted in GBC_HANDSHAKE_RESTARTS)
};

/// How many times in a row kRestartProcess restarts a process before it only warns.
constexpr int kMaxHandshakeRestarts = 5;

/// Which security files a participant uses. An empty `dir` means no DDS Security.
struct SecurityOptions {
  std::string dir;       ///< the --secure DIR: ca.pem, governance.p7s and one subdirectory per identity
  std::string identity;  ///< the subdirectory: a stage name ("segmenter", ...), "tools" or "controller"
  HandshakeStallAction on_stall = HandshakeStallAction::kWarn;  ///< what to do about a stalled handshake
  /// Seconds a peer may be announced without a completed handshake before it counts as stalled
  /// (a handshake takes well under 2 s even on a loaded 2-core machine); > 0.
  double stall_seconds = 6;
};

/// The files of one identity in a --secure directory (absolute or as given).
struct SecurityFiles {
  std::string ca;           ///< DIR/ca.pem: the identity CA, also the permissions CA
  std::string governance;   ///< DIR/governance.p7s: the domain rules, signed by the CA
  std::string certificate;  ///< DIR/<identity>/cert.pem: the identity's certificate
  std::string private_key;  ///< DIR/<identity>/key.pem: its private key (unencrypted PEM)
  std::string permissions;  ///< DIR/<identity>/permissions.p7s: its grant, signed by the CA
};

/// The file names of `options` (no file is read). @throws std::invalid_argument for an empty
/// dir or an identity that is not [a-z0-9_-]+ (it names a subdirectory).
SecurityFiles security_files(const SecurityOptions& options);

/// What check_security_files found.
struct SecurityCheck {
  SecurityFiles files;                 ///< the files checked
  std::vector<std::string> problems;   ///< one sentence per problem, each naming its file; empty: usable
  std::string subject;                 ///< the certificate's subject (RFC 2253), once it could be read
  bool ok() const { return problems.empty(); }
};

/// Checks what Fast DDS will check when a participant joins `domain` with these files, at time
/// `now` (seconds since the epoch): every file exists and is readable; ca.pem and cert.pem are
/// PEM certificates signed with an algorithm Fast DDS knows (ECDSA or RSA with SHA-256), cert.pem
/// is signed by ca.pem and valid now; key.pem is cert.pem's private
/// key; governance.p7s and permissions.p7s are S/MIME documents signed by ca.pem (not changed
/// since); the governance has a rule for `domain`; the permissions hold a grant for the
/// certificate's subject that is valid now (its dates read as local time, as Fast DDS 2.9 reads
/// them) and allows something on `domain`. Every problem found is listed, not only the first.
/// @throws std::invalid_argument as security_files.
SecurityCheck check_security_files(const SecurityOptions& options, int domain, std::time_t now = std::time(nullptr));

/// The participant properties that enable DDS Security with the files of `options`, after
/// check_security_files passed.
/// @throws std::runtime_error listing every problem check_security_files found, naming the
///         directory, the identity and each file.
eprosima::fastrtps::rtps::PropertyPolicy security_properties(const SecurityOptions& options, int domain);

}  // namespace gbc::dds
