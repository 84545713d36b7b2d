#!/usr/bin/env bash
# The layers of docs/architecture.md, checked on the sources: what a layer must not include.
#   tools/check_layers.sh     (exit 1 naming every file:line that reaches above its layer)
# - keys: no YAML, no configuration, no DDS (the cores declare their keys with it);
# - common (under transport): no DDS, no transport, no runtime;
# - the cores (include/ and src/ of every component but replay and run, which are above transport):
#   no DDS, no transport, no runtime, no generated message types. Their node/ directories are the
#   processes, above all of these.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
status=0
dds='fastdds/|fastrtps/|dds/dds\.h|transport/|runtime/|[a-z0-9_]+_msgs\.h|nav_msgs\.h'

check() {  # check LAYER REGEX DIR...
  local layer="$1" forbidden="$2"
  shift 2
  local found
  found="$(grep -rnE "^#include [<\"]($forbidden)" "$@" 2>/dev/null || true)"
  if [[ -n "$found" ]]; then
    echo "check_layers: $layer: an include from above the layer:" >&2
    echo "$found" >&2
    status=1
  fi
}

check keys "yaml-cpp/|common/|$dds" components/keys/include components/keys/src
check common "$dds" components/common/include components/common/src
cores=()
for dir in components/*/; do
  name="$(basename "$dir")"
  case "$name" in common | keys | transport | runtime | replay | run) continue ;; esac
  for part in include src; do [[ -d "$dir$part" ]] && cores+=("$dir$part"); done
done
check "the cores" "$dds" "${cores[@]}"
if ((status == 0)); then echo "check_layers: keys, common and ${#cores[@]} core directories stay under transport"; fi
exit "$status"
