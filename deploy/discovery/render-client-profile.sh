#!/usr/bin/env bash
# render-client-profile.sh [--env FILE] OUT.xml: writes the discovery-server client profile of a
# host (deploy/discovery/client.xml.in with the two servers' addresses filled in).
#
# The addresses come from the environment, or from FILE (a host.env: KEY=value lines):
#   GBC_DS_PRIMARY=ADDRESS:PORT   the primary server (fastdds discovery -i 0)
#   GBC_DS_BACKUP=ADDRESS:PORT    the backup server  (fastdds discovery -i 1)
# ADDRESS is an IPv4 address or a host name (resolved now, to IPv4: Fast DDS 2.9 locators take
# addresses); PORT defaults to 11811. GBC_DS_TEMPLATE overrides the template (default:
# client.xml.in next to this script). OUT is replaced atomically, so running services that read
# it at their start never see half a file.
set -euo pipefail
me=$(basename "$0")
usage() {
  echo "usage: $me [--env FILE] OUT.xml  (GBC_DS_PRIMARY, GBC_DS_BACKUP = ADDRESS:PORT)" >&2
  exit 2
}
env_file=
while [ $# -gt 0 ]; do
  case "$1" in
    --env) [ $# -ge 2 ] || usage; env_file=$2; shift 2 ;;
    -h | --help) usage ;;
    -*) echo "$me: unknown option '$1'" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || usage
out=$1
if [ -n "$env_file" ]; then
  [ -r "$env_file" ] || { echo "$me: cannot read the environment file '$env_file'" >&2; exit 2; }
  set -a
  # shellcheck disable=SC1090
  . "$env_file"
  set +a
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
template=${GBC_DS_TEMPLATE:-$here/client.xml.in}
[ -r "$template" ] || { echo "$me: cannot read the template '$template'" >&2; exit 2; }

# "ADDRESS:PORT" of variable $1 -> "IPV4 PORT"
split_entry() {
  local variable=$1 entry=${!1:-} address port ip
  if [ -z "$entry" ]; then
    echo "$me: $variable is not set (ADDRESS:PORT of a discovery server)" >&2
    return 2
  fi
  address=${entry%%:*}
  port=11811
  if [ "$entry" != "$address" ]; then port=${entry#*:}; fi
  if ! [[ "$port" =~ ^[0-9]+$ ]] || [ "$port" -lt 1 ] || [ "$port" -gt 65535 ]; then
    echo "$me: $variable='$entry': the port must be in [1, 65535]" >&2
    return 2
  fi
  if [[ "$address" =~ ^[0-9]+\.[0-9]+\.[0-9]+\.[0-9]+$ ]]; then
    ip=$address
  else
    ip=$(getent ahostsv4 "$address" 2> /dev/null | awk 'NR == 1 { print $1 }' || true)
    if [ -z "$ip" ]; then
      echo "$me: $variable='$entry': the host name '$address' does not resolve to an IPv4 address" >&2
      return 2
    fi
  fi
  echo "$ip $port"
}
read -r primary_address primary_port < <(split_entry GBC_DS_PRIMARY) || exit 2
read -r backup_address backup_port < <(split_entry GBC_DS_BACKUP) || exit 2
[ -n "${primary_address:-}" ] && [ -n "${backup_address:-}" ] || exit 2

mkdir -p "$(dirname "$out")"
tmp=$(mktemp "$out.XXXXXX")
trap 'rm -f "$tmp"' EXIT
sed -e "s/@GBC_DS_PRIMARY_ADDRESS@/$primary_address/g" -e "s/@GBC_DS_PRIMARY_PORT@/$primary_port/g" \
    -e "s/@GBC_DS_BACKUP_ADDRESS@/$backup_address/g" -e "s/@GBC_DS_BACKUP_PORT@/$backup_port/g" \
    "$template" > "$tmp"
if grep -q '@GBC_[A-Z_]*@' "$tmp"; then
  echo "$me: placeholders left in $template: $(grep -o '@GBC_[A-Z_]*@' "$tmp" | sort -u | tr '\n' ' ')" >&2
  exit 1
fi
chmod 0644 "$tmp"
mv -f "$tmp" "$out"
trap - EXIT
echo "$me: $out: discovery servers $primary_address:$primary_port (primary), $backup_address:$backup_port (backup)" >&2
