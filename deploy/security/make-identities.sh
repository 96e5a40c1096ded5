#!/usr/bin/env bash
# Makes the DDS Security files of gbc (Fast DDS builtin plugins PKI-DH, Access-Permissions,
# AES-GCM-GMAC) into OUT_DIR, with openssl only:
#
#   OUT_DIR/ca.pem                       identity CA = permissions CA (ECDSA prime256v1, self-signed)
#   OUT_DIR/ca-private/ca.key            its private key: keep it off the robot hosts
#   OUT_DIR/governance.xml, .p7s         domain rules (the .p7s is what the processes load)
#   OUT_DIR/<identity>/cert.pem, key.pem the identity's certificate (signed by the CA) and key
#   OUT_DIR/<identity>/permissions.xml, permissions.p7s   what the identity may publish/subscribe
#
# Identities: segmenter fitter classifier planner (the services; each uses its stage name),
# tools (gbc submit/status/watch/record/replay) and controller (reads GraspResult only).
# A process started with `--secure OUT_DIR` loads ca.pem, governance.p7s and its identity's
# directory. An existing CA in OUT_DIR is reused (so identities can be added or re-issued
# without re-keying every host); governance and the chosen permissions are re-signed.
#
# Usage: make-identities.sh OUT_DIR [--days N] [--ca-days N] [--domains MIN-MAX]
#                           [--identities a,b,...] [--valid-from YYYY-MM-DDTHH:MM:SS]
#                           [--valid-until YYYY-MM-DDTHH:MM:SS]
#   --days N         validity of identity certificates and permission grants from now (default 365)
#   --ca-days N      validity of a new CA (default 3650)
#   --domains A-B    DDS domains the governance and grants cover (default 0-232)
#   --identities     which identities to (re)make (default all six); any [a-z0-9_-] name is
#                    accepted: names other than the six get the controller's rights
#   --valid-from/--valid-until  explicit validity (UTC) of the identities' certificates and
#                    grants instead of --days (e.g. a window in the past, to test expiry)
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "make-identities: $*" >&2; exit 2; }

[ $# -ge 1 ] || { usage >&2; exit 2; }
case "$1" in -h|--help) usage; exit 0 ;; esac
out=$1; shift
days=365 ca_days=3650 domain_min=0 domain_max=232
identities=segmenter,fitter,classifier,planner,tools,controller
valid_from='' valid_until=''
while [ $# -gt 0 ]; do
  case "$1" in
    --days) days=${2:?--days needs N}; shift 2 ;;
    --ca-days) ca_days=${2:?--ca-days needs N}; shift 2 ;;
    --domains) range=${2:?--domains needs MIN-MAX}; domain_min=${range%-*}; domain_max=${range#*-}; shift 2 ;;
    --identities) identities=${2:?--identities needs a list}; shift 2 ;;
    --valid-from) valid_from=${2:?--valid-from needs a date}; shift 2 ;;
    --valid-until) valid_until=${2:?--valid-until needs a date}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
[[ $days =~ ^[1-9][0-9]*$ ]] || die "--days must be a positive integer, got '$days'"
[[ $ca_days =~ ^[1-9][0-9]*$ ]] || die "--ca-days must be a positive integer, got '$ca_days'"
[[ $domain_min =~ ^[0-9]+$ && $domain_max =~ ^[0-9]+$ && $domain_min -le $domain_max && $domain_max -le 232 ]] ||
  die "--domains must be MIN-MAX within 0-232, got '$domain_min-$domain_max'"
if [ -n "$valid_from$valid_until" ]; then
  [ -n "$valid_from" ] && [ -n "$valid_until" ] || die "--valid-from and --valid-until go together"
  for d in "$valid_from" "$valid_until"; do
    [[ $d =~ ^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}$ ]] || die "dates are YYYY-MM-DDTHH:MM:SS (UTC), got '$d'"
  done
fi
IFS=',' read -r -a names <<<"$identities"
[ ${#names[@]} -gt 0 ] || die "--identities needs at least one name"
for name in "${names[@]}"; do
  [[ $name =~ ^[a-z0-9_-]+$ ]] || die "identity names are [a-z0-9_-]+, got '$name'"
done
command -v openssl >/dev/null || die "openssl is not installed (deploy/install-deps.sh installs it)"

# Validity of certificates and grants: ISO for the XML, YYYYMMDDHHMMSSZ for openssl ca.
if [ -n "$valid_from" ]; then
  not_before=$valid_from not_after=$valid_until
else
  # A day early: Fast DDS 2.9 reads the grant dates as local time (mktime), so a "now" in UTC
  # would not be valid yet on a host east of Greenwich.
  not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
fi
asn1_time() { echo "${1//[-:T]/}Z"; }

mkdir -p "$out/ca-private"
chmod 700 "$out/ca-private"
ca_key=$out/ca-private/ca.key ca_cert=$out/ca.pem

# --- the CA (made once) ---------------------------------------------------------------------
if [ ! -f "$ca_key" ] || [ ! -f "$ca_cert" ]; then
  (umask 077 && openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key")
  openssl req -new -x509 -sha256 -key "$ca_key" -out "$ca_cert" -days "$ca_days" \
    -subj "/O=gbc/CN=gbc DDS CA" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"
  echo "make-identities: new CA $ca_cert"
else
  echo "make-identities: reusing the CA $ca_cert"
fi

# openssl ca wants a database; a throw-away one per run (serials come from random numbers).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
touch "$work/index.txt"
cat >"$work/ca.cnf" <<EOF
[ ca ]
default_ca = gbc_ca
[ gbc_ca ]
database = $work/index.txt
new_certs_dir = $work
certificate = $ca_cert
private_key = $ca_key
default_md = sha256
policy = policy_any
unique_subject = no
copy_extensions = none
email_in_dn = no
rand_serial = yes
[ policy_any ]
organizationName = supplied
commonName = supplied
[ identity_ext ]
basicConstraints = critical,CA:FALSE
keyUsage = critical,digitalSignature,keyAgreement
EOF

# Signs an XML document as S/MIME (text/plain, detached multipart/signed: what Fast DDS reads).
sign() { openssl smime -sign -in "$1" -text -out "$2" -signer "$ca_cert" -inkey "$ca_key" -md sha256; }

domains_xml="<domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>"

# --- governance -----------------------------------------------------------------------------
# Every participant authenticates (no unauthenticated join, join access control); discovery and
# liveliness are encrypted, every RTPS message is signed, and on every gbc topic the submessages
# and the payloads are encrypted (AES-GCM) with read and write access control. These are also
# the protection kinds of ROS 2's sros2 defaults.
cat >"$out/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- gbc DDS Security governance (made by deploy/security/make-identities.sh) -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains_xml
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>gbc/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$out/governance.xml" "$out/governance.p7s"

# --- what each identity may do ----------------------------------------------------------------
# Taken from what each process creates (services/*/*_main.cpp, services/dds/stage_runtime.cpp:
# every stage writes and reads gbc/ServiceStatus and reads gbc/GraspResult; services/cli/*).
publishes() {
  case "$1" in
    segmenter) echo "gbc/SegmentedMesh gbc/ServiceStatus" ;;
    fitter) echo "gbc/PartModels gbc/ServiceStatus" ;;
    classifier) echo "gbc/HandleChoice gbc/ServiceStatus" ;;
    planner) echo "gbc/GraspResult gbc/ServiceStatus" ;;
    tools) echo "gbc/*" ;;  # submit writes MeshRequest; replay writes any recorded topic
    *) echo "" ;;           # controller
  esac
}
subscribes() {
  case "$1" in
    segmenter) echo "gbc/MeshRequest gbc/ServiceStatus gbc/GraspResult" ;;
    fitter) echo "gbc/SegmentedMesh gbc/ServiceStatus gbc/GraspResult" ;;
    classifier) echo "gbc/PartModels gbc/ServiceStatus gbc/GraspResult" ;;
    planner) echo "gbc/SegmentedMesh gbc/HandleChoice gbc/ServiceStatus gbc/GraspResult" ;;
    tools) echo "gbc/*" ;;  # submit, status, watch, record
    *) echo "gbc/GraspResult" ;;
  esac
}
# One <topics> per topic: older Fast DDS parsers keep only the last <topic> of a <topics>.
topics_xml() {
  local t
  for t in $1; do printf '          <topics><topic>%s</topic></topics>\n' "$t"; done
}

for name in "${names[@]}"; do
  dir=$out/$name
  mkdir -p "$dir"
  (umask 077 && openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem")
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/O=gbc/CN=$name" -out "$work/$name.csr"
  openssl ca -batch -notext -config "$work/ca.cnf" -extensions identity_ext -in "$work/$name.csr" \
    -out "$dir/cert.pem" -startdate "$(asn1_time "$not_before")" -enddate "$(asn1_time "$not_after")" 2>"$work/ca.log" ||
    { cat "$work/ca.log" >&2; die "openssl ca could not sign the certificate of '$name'"; }
  pub=$(publishes "$name") sub=$(subscribes "$name")
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- gbc DDS Security permissions of '$name' (made by deploy/security/make-identities.sh) -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="gbc_$name">
      <subject_name>CN=$name,O=gbc</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        $domains_xml
EOF
    if [ -n "$pub" ]; then
      echo "        <publish>"; topics_xml "$pub"; echo "        </publish>"
    fi
    echo "        <subscribe>"; topics_xml "$sub"; echo "        </subscribe>"
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "make-identities: $name (CN=$name,O=gbc) valid $not_before .. $not_after UTC"
done
echo "make-identities: done; start processes with --secure $out"
