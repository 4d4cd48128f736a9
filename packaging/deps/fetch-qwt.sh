#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fetch Qwt 6.3.0's upstream tarball from Debian's own source package (the suite that
# carries libqwt-qt6-dev), with the mirror read from this machine's apt sources.
# Usage: fetch-qwt.sh DEST_DIR    -> DEST_DIR/qwt_6.3.0.orig.tar.bz2 (sha256 verified)
set -euo pipefail
dest=${1:?usage: fetch-qwt.sh DEST_DIR}
tarball=qwt_6.3.0.orig.tar.bz2
sha256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
mkdir -p "$dest"
verify() { echo "$sha256  $dest/$tarball" | sha256sum -c --status; }
if [ -f "$dest/$tarball" ] && verify; then exit 0; fi

# The first Debian mirror URI configured on this machine (deb822 or one-line format).
mirror=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | grep -v security | head -n1 || true)
if [ -z "$mirror" ]; then
  mirror=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list | awk '{print $2}' | grep -v security | head -n1 || true)
fi
[ -n "$mirror" ] || { echo "fetch-qwt: no Debian mirror found in /etc/apt/sources" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/parts"
for suite in trixie sid; do
  printf 'deb-src [trusted=yes] %s %s main\n' "$mirror" "$suite" >"$work/sources.list"
  opts=(-o Dir::Etc::SourceList="$work/sources.list" -o Dir::Etc::SourceParts="$work/parts"
        -o Dir::State::Lists="$work/lists" -o APT::Get::List-Cleanup=0
        -o Acquire::AllowInsecureRepositories=1 -o Acquire::AllowDowngradeToInsecureRepositories=1)
  apt-get "${opts[@]}" update >"$work/update.log" 2>&1 || true
  # The .dsc or debian tarball may 404; only the upstream tarball matters.
  (cd "$work" && apt-get "${opts[@]}" source --download-only qwt >"$work/source.log" 2>&1) || true
  if [ -f "$work/$tarball" ]; then
    cp "$work/$tarball" "$dest/$tarball"
    break
  fi
  # apt-get source gives up on the first 404; fetch the tarball from the pool it named.
  url=$(grep -ho "[a-z]*://[^ ']*/$tarball" "$work/source.log" | head -n1 || true)
  [ -n "$url" ] || url="$mirror/pool/main/q/qwt/$tarball"
  if command -v curl >/dev/null && curl -fsSL -o "$dest/$tarball" "$url"; then break; fi
done
[ -f "$dest/$tarball" ] || { echo "fetch-qwt: could not download $tarball from $mirror" >&2; exit 1; }
verify || { echo "fetch-qwt: $tarball checksum mismatch (expected $sha256)" >&2; rm -f "$dest/$tarball"; exit 1; }
echo "fetch-qwt: $dest/$tarball verified"
