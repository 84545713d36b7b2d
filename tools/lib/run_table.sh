# Sourced by the scripts that print a table of `ddslam run` figures (tools/*_table.sh): builds what
# the runs need, sets `ddslam` to the CLI and `out` to the directory the runs write into (the
# script's first argument, kept; else a temporary one, removed at exit). Expects `repo_root`.
"$repo_root/tools/setup.sh" --processes >&2
ddslam="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin/ddslam"
out="${1:-}"
[ -n "$out" ] && mkdir -p "$out"
if [ -z "$out" ]; then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
fi
