#!/usr/bin/env bash
# deploy/systemd/install.sh [--build-dir DIR] [--root DIR]: installs gbc on this host for systemd
# (run it on every host, after deploy/build.sh):
#   /opt/gbc/bin            gbc, gbc-segmenter, gbc-fitter, gbc-classifier, gbc-planner,
#                           gbc-discovery-server, gbcctl
#   /opt/gbc/share          dds/ (qos.xml, cross_host.xml, local.xml), discovery/ (server.xml,
#                           client.xml.in, render-client-profile.sh), config/gbc_defaults.yaml,
#                           model/handle_model.yml, hands/, doc/README.md (the installed programs
#                           use share/dds/qos.xml and share/model/handle_model.yml by default)
#   /etc/systemd/system     gbc-{segmenter,fitter,classifier,planner,discovery}@.service, gbc.target
#   /etc/gbc/host.env       from host.env.example, only if absent (edit it, then `gbcctl configure`)
#   /etc/gbc/dds-profile.xml  rendered from host.env (discovery-server client profile)
#   /etc/sysctl.d/90-gbc-udp-buffers.conf  UDP socket buffer maxima for 10 MB samples
# --root DIR installs under DIR instead of / (a staging tree: nothing is reloaded or applied).
# Afterwards: edit /etc/gbc/host.env, `gbcctl configure`, `gbcctl start discovery primary` on the
# primary server's host, `gbcctl start segmenter fitter:2 ...` on each host.
set -euo pipefail
me=$(basename "$0")
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir=${GBC_BUILD_DIR:-$repo/build}
root=
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --root) root=${2%/}; shift 2 ;;
    -h | --help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "$me: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
prefix=/opt/gbc
for binary in services/gbc-segmenter services/gbc-fitter services/gbc-classifier services/gbc-planner services/cli/gbc; do
  [ -x "$build_dir/$binary" ] || { echo "$me: $build_dir/$binary is missing: run deploy/build.sh first (or --build-dir)" >&2; exit 2; }
done

install -d "$root$prefix/bin" "$root$prefix/share/dds" "$root$prefix/share/discovery" "$root$prefix/share/config" \
  "$root$prefix/share/hands" "$root$prefix/share/model" "$root$prefix/share/doc" "$root/etc/gbc" "$root/etc/systemd/system" "$root/etc/sysctl.d"
install -m 0755 "$build_dir/services/gbc-segmenter" "$build_dir/services/gbc-fitter" "$build_dir/services/gbc-classifier" \
  "$build_dir/services/gbc-planner" "$build_dir/services/cli/gbc" "$repo/deploy/discovery/gbc-discovery-server" \
  "$repo/deploy/systemd/gbcctl" "$root$prefix/bin/"
install -m 0644 "$repo/deploy/dds/qos.xml" "$repo/deploy/dds/cross_host.xml" "$repo/deploy/dds/local.xml" "$root$prefix/share/dds/"
install -m 0644 "$repo/deploy/discovery/server.xml" "$repo/deploy/discovery/client.xml.in" "$root$prefix/share/discovery/"
install -m 0755 "$repo/deploy/discovery/render-client-profile.sh" "$root$prefix/share/discovery/"
install -m 0644 "$repo/common/config/gbc_defaults.yaml" "$root$prefix/share/config/"
install -m 0644 "$repo"/deploy/hands/*.yaml "$root$prefix/share/hands/"
install -m 0644 "$repo/common/classify/model/handle_model.yml" "$root$prefix/share/model/"
install -m 0644 "$repo/README.md" "$root$prefix/share/doc/"
install -m 0644 "$repo"/deploy/systemd/*@.service "$repo/deploy/systemd/gbc.target" "$root/etc/systemd/system/"
install -m 0644 "$repo/deploy/dds/90-gbc-udp-buffers.conf" "$root/etc/sysctl.d/"
if [ ! -e "$root/etc/gbc/host.env" ]; then
  install -m 0644 "$repo/deploy/systemd/host.env.example" "$root/etc/gbc/host.env"
  echo "$me: wrote $root/etc/gbc/host.env from the example: set GBC_DOMAIN and the discovery servers"
fi
"$root$prefix/share/discovery/render-client-profile.sh" --env "$root/etc/gbc/host.env" "$root/etc/gbc/dds-profile.xml"

if [ -z "$root" ]; then
  sysctl -q --system > /dev/null || echo "$me: sysctl --system failed; set net.core.rmem_max/wmem_max by hand" >&2
  if [ -d /run/systemd/system ]; then systemctl daemon-reload; fi
fi
echo "$me: installed into ${root:-/} (binaries in $prefix/bin). Next: edit /etc/gbc/host.env, gbcctl configure, gbcctl start ..."
