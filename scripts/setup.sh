#!/usr/bin/env bash
# Installs the system packages the build needs (Debian/Ubuntu), only those that are missing.
# Idempotent: a second run installs nothing and prints nothing but the check.
set -euo pipefail
needed=(cmake g++ pkg-config libclang-dev libssl-dev coinor-libipopt-dev libfontconfig1-dev libfreetype-dev)
missing=()
for pkg in "${needed[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
