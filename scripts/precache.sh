#!/usr/bin/env bash
# Write www/precache.json: every file the page can fetch (the offline copy of the service
# worker, www/sw.js) and a version that changes whenever any of them does. Run by `make stage`.
set -euo pipefail
cd "$(dirname "$0")/../www"
files=$(find . -type f ! -name precache.json ! -name sw.js ! -name '.*' | sed 's#^\./##' | LC_ALL=C sort)
version=$(printf '%s\n' $files | xargs sha256sum | sha256sum | cut -c1-16)
{
  printf '{"version": "%s", "files": [' "$version"
  printf '%s\n' $files | sed 's/.*/"&"/' | paste -sd, | tr -d '\n'
  printf ']}\n'
} > precache.json
echo "precache: $(printf '%s\n' $files | wc -l) files, version $version"
