#!/usr/bin/env bash
# ddslam beside what a user would pick instead from Debian: MRPT's icp-slam (ICP scan-to-map, no
# loop closure) on the bundled CARMEN logs, this machine, the same data. (MRPT's rbpf-slam needs a
# rawlog of action / sensory-frame pairs; carmen2rawlog writes observations only, on which Debian's
# rbpf-slam 2.5.8 stops with a segmentation fault, and the conversion is RawLogViewer's, a GUI:
# docs/performance.md.) For each log and tool: wall time, CPU time (the
# processes' user + system, children included), the largest process's peak resident memory, and
# the accuracy on the log's reference (the Kuemmerle relations for the Intel logs, ATE against the
# reference trajectory for the drifted logs). A benchmark, outside .ci/run.
#   tools/compare_mrpt.sh [--out DIR] [LOG.clf.gz ...]    (default: every bundled log, DIR /tmp/ddslam-mrpt)
# icp-slam reads the rawlog carmen2rawlog writes from the log (in file order, one step per laser
# line and per odometry sample); each scan's pose is its estimate after that scan
# (log_estimated_path.txt), stamped with the scan's own stamp, as ddslam's trajectory.tum is.
# ddslam runs `ddslam run LOG` with its defaults (tinyslam, loop closure on, Cyclone DDS, lossless).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="/tmp/ddslam-mrpt"
logs=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,12p "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) logs+=("$1"); shift ;;
  esac
done
if ((${#logs[@]} == 0)); then
  logs=("$repo_root"/tests/data/carmen/intel.clf.gz "$repo_root"/tests/data/carmen/intel-full.clf.gz
        "$repo_root"/tests/data/carmen-drifted/*-drifted.clf.gz)
fi
"$repo_root/tools/setup.sh" --processes --mrpt
ddslam="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin/ddslam"
mkdir -p "$out"
table="$out/compare.md"
{
  echo "| log | scans | data s | tool | wall s | x real time | CPU s | largest process MB | accuracy |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$table"

# The reference of a log: "relations FILE" or "ate FILE".
reference_of() {
  local log="$1" dir base
  dir="$(dirname "$log")"
  base="$(basename "$log" .clf.gz)"
  if [[ -f "$dir/${base%-drifted}-reference.tum" ]]; then
    echo "ate $dir/${base%-drifted}-reference.tum"
  elif [[ -f "$dir/intel.relations.gz" && "$base" == intel* ]]; then
    echo "relations $dir/intel.relations.gz"
  else
    echo "none -"
  fi
}

# The accuracy of TRAJ.tum on the reference, as the table shows it.
score() {
  local traj="$1" kind="$2" ref="$3" json
  case "$kind" in
    relations)
      json="$("$ddslam" eval relations "$traj" "$work/reference.relations" --json)"
      echo "$json" | sed -E 's/.*"translation_m": \{[^}]*"mean": ([0-9.]+)[^}]*\}, "rotation_deg": \{[^}]*"mean": ([0-9.]+).*/relations \1 m, \2 deg/' ;;
    ate)
      json="$("$ddslam" eval ate "$traj" "$ref" --json)"
      echo "$json" | sed -E 's/.*"rmse_m": ([0-9.]+).*/ATE \1 m/' ;;
    *) echo "-" ;;
  esac
}

# timed LABEL COMMAND...: the command under GNU time in the work directory (its output in
# LABEL.out, LABEL.err); sets wall_s, cpu_s, rss_mb.
timed() {
  local label="$1"
  shift
  (cd "$work" && /usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" "$@" > "$work/$label.out" 2> "$work/$label.err")
  read -r wall_s user_s sys_s rss_kb < "$work/time.txt"
  cpu_s="$(awk -v u="$user_s" -v s="$sys_s" 'BEGIN { printf "%.1f", u + s }')"
  rss_mb="$(awk -v k="$rss_kb" 'BEGIN { printf "%.0f", k / 1024 }')"
}

# icp-slam's log_estimated_path.txt (step x y yaw) as TUM: the pose after each scan step, at the
# scan's stamp (the k-th scan entry of the rawlog is the k-th laser line of the log), sorted by
# stamp, the last pose of a repeated stamp kept.
path_to_tum() {
  local path="$1" tum="$2"
  awk '
    FILENAME == ARGV[1] { stamp[++lines] = $1; next }                       # laser stamps, file order
    FILENAME == ARGV[2] { is_scan[FNR - 1] = ($NF ~ /CObservation2DRangeScan/); next }  # entry classes
    is_scan[$1] { k++; printf "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamp[k], $2, $3, sin($4 / 2), cos($4 / 2) }
  ' "$work/stamps.txt" "$work/out.txt" "$path" | sort -s -k1,1g | awk '{ last[$1] = $0; if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 } }
    END { for (i = 1; i <= n; i++) print last[order[i]] }' > "$tum"
}

# row TOOL TRAJ.tum: the table's line for the log being compared (its name, scans, span, reference)
# and the last timed command's wall_s, cpu_s and rss_mb.
row() {
  local accuracy factor
  accuracy="$(score "$2" "$kind" "$ref")"
  factor="$(awk -v d="$span_s" -v w="$wall_s" 'BEGIN { if (w > 0) printf "x%.0f", d / w; else printf "-" }')"
  echo "| $name | $scans | $span_s | $1 | $wall_s | $factor | $cpu_s | $rss_mb | $accuracy |" | tee -a "$table"
}

for log in "${logs[@]}"; do
  log="$(realpath "$log")"
  name="$(basename "$log" .clf.gz)"
  work="$out/$name"
  rm -rf "$work" && mkdir -p "$work"
  read -r kind ref < <(reference_of "$log")
  [[ "$kind" == relations ]] && zcat "$ref" > "$work/reference.relations"
  zcat -f "$log" > "$work/log.clf"
  # The laser lines' ipc_timestamp, in file order (FLASER n r1..rn x y th ox oy oth ipc ...).
  if grep -q '^ROBOTLASER\|^RAWLASER' "$work/log.clf"; then
    echo "compare_mrpt: $log: only FLASER laser lines are read here (the bundled logs have no others)" >&2
    exit 2
  fi
  awk '$1 == "FLASER" { print $($2 + 9) }' "$work/log.clf" > "$work/stamps.txt"
  scans="$(wc -l < "$work/stamps.txt")"
  # A log whose stamps repeat (csail's) is replayed by ddslam on a synthetic clock, scan k at
  # (k + 1) * 0.1 s (docs/run.md); the comparison stamps it so for every tool.
  if (($(sort -u "$work/stamps.txt" | wc -l) < scans)); then
    awk '{ printf "%.1f\n", NR * 0.1 }' "$work/stamps.txt" > "$work/stamps.synthetic" && mv "$work/stamps.synthetic" "$work/stamps.txt"
  fi
  # Debian's carmen2rawlog (MRPT 2.5.8) stamps each observation at 1e-6 * ipc_timestamp
  # microseconds (a unit slip): every scan of a log falls within one millisecond, icp-slam's pose
  # extrapolation sees no time pass, and its estimate stands still after the first scans. It is
  # given the laser lines with their stamps times 1e12, so that the observations carry the log's
  # own times (stamps.txt: the synthetic clock's for a log whose stamps repeat).
  awk 'FILENAME == ARGV[1] { stamp[NR] = $1; next }
       $1 == "FLASER" { $($2 + 9) = sprintf("%.0f", stamp[++k] * 1e12) } { print }' \
    "$work/stamps.txt" "$work/log.clf" > "$work/log.mrpt.clf"
  span_s="$(sort -g "$work/stamps.txt" | awk 'NR == 1 { first = $1 } { last = $1 } END { printf "%.0f", last - first }')"
  carmen2rawlog -i "$work/log.mrpt.clf" -o "$work/log.rawlog" -w -q > "$work/carmen2rawlog.out" 2>&1
  (cd "$work" && rawlog-edit -i log.rawlog --list-timestamps > rawlog-edit.out 2>&1)  # writes out.txt
  timed icp-slam icp-slam "$repo_root/tools/mrpt/icp-slam.ini" log.rawlog
  path_to_tum "$work/icp-slam/log_estimated_path.txt" "$work/icp-slam.tum"
  row "MRPT icp-slam" "$work/icp-slam.tum"
  # The odometry icp-slam read, through the same step-to-stamp mapping: it must score as the
  # log's dead reckoning does in ddslam run's report (a check of the mapping).
  path_to_tum "$work/icp-slam/log_odometry_path.txt" "$work/odometry.tum"
  wall_s=- cpu_s=- rss_mb=-
  row "the log's odometry (icp-slam's input)" "$work/odometry.tum"
  timed ddslam "$ddslam" run "$log" --out "$work/ddslam"
  row "ddslam run (tinyslam, loop closure)" "$work/ddslam/trajectory.tum"
done
echo "tools/compare_mrpt.sh: the table is in $table"
