#!/usr/bin/env bash
# FastSLAM's association and proposal tables (docs/fastslam.md), from the core run directly over the
# data (fastslam_offline, two runs at a time), mean and std over seeds:
#  1. MRCLAM Dataset 6 robot 1: known association vs maximum likelihood with ids as a hint and with
#     ids ignored (id_weight 0), FastSLAM 1.0 and 2.0; ATE, landmark RMSE (paired by position for ml),
#     landmarks in the final map, wrong associations (sightings given to a landmark of another id).
#  2. FastSLAM 1.0 vs 2.0 at 10, 30 and 100 particles on MRCLAM robot 1 and the simulated room (known
#     association), and the plot docs/images/fastslam_proposal.png (headless Chromium draws the SVG).
# `ddslam run` measures single configurations through the real processes (docs/fastslam.md).
#   tools/fastslam_association_table.sh [SEEDS] [PNG]    (default 10 seeds, docs/images/fastslam_proposal.png)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh" >&2
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
seeds="${1:-10}"
png="${2:-$repo_root/docs/images/fastslam_proposal.png}"
mrclam="$repo_root/tests/data/mrclam/Dataset6"
room="$repo_root/config/sim/room.yaml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# One line per run: "LABEL|<fastslam_offline's two lines joined>".
runs() {
  while read -r label data settings; do
    for seed in $(seq 1 "$seeds"); do
      printf '%s|%q %q --config %q %s --set fastslam.seed=%s\n' "$label" "$bin/fastslam_offline" "$data" \
        "$repo_root/config/fastslam.yaml" "$settings" "$seed"
    done
  done | xargs -P 2 -d '\n' -I{} sh -c 'line="{}"; label="${line%%|*}"; cmd="${line#*|}";
    printf "%s|%s\n" "$label" "$(eval "$cmd" 2>&1 | tr "\n" " ")"'
}

# Mean +- std per label of: ATE, landmark RMSE, final landmarks, wrong associations %.
summarise() {
  awk -F'|' '
    {
      label = $1; line = $2
      if (!(label in n)) order[++labels] = label
      k = ++n[label]
      match(line, /ATE [0-9.]+/); ate[label, k] = substr(line, RSTART + 4, RLENGTH - 4)
      match(line, /RMSE [0-9.]+/); lm[label, k] = substr(line, RSTART + 5, RLENGTH - 5)
      match(line, /landmarks [0-9]+ RMSE/); count[label, k] = substr(line, RSTART + 10, RLENGTH - 15)
      wrong[label, k] = 0
      if (match(line, /\([0-9.]+ %\)/)) wrong[label, k] = substr(line, RSTART + 1, RLENGTH - 4)
      if (match(line, /final map [0-9]+/)) count[label, k] = substr(line, RSTART + 10, RLENGTH - 10)
    }
    function stats(a, label,  i, s, mu, v) {
      s = 0; for (i = 1; i <= n[label]; ++i) s += a[label, i]; mu = s / n[label]
      v = 0; for (i = 1; i <= n[label]; ++i) v += (a[label, i] - mu) ^ 2
      return sprintf("%.3f +- %.3f", mu, sqrt(v / n[label]))
    }
    END {
      for (i = 1; i <= labels; ++i) {
        l = order[i]
        printf "%s|%d|%s|%s|%s|%s\n", l, n[l], stats(ate, l), stats(lm, l), stats(count, l), stats(wrong, l)
      }
    }'
}

echo "## MRCLAM Dataset 6 robot 1, 100 particles, $seeds seeds"
echo
echo "| association | proposal | id_weight | ATE m | landmark RMSE m | landmarks in the map | wrong associations % |"
echo "|---|---|---|---|---|---|---|"
runs <<EOF | summarise | sort -t'|' -k1,1 | while IFS='|' read -r label n ate lm count wrong; do
a_known_1 $mrclam --robot 1 --set fastslam.association=known
b_known_2 $mrclam --robot 1 --set fastslam.association=known --set fastslam.proposal=fastslam2
c_ml_1_1 $mrclam --robot 1 --set fastslam.association=ml --set fastslam.id_weight=1
d_ml_2_1 $mrclam --robot 1 --set fastslam.association=ml --set fastslam.id_weight=1 --set fastslam.proposal=fastslam2
e_ml_1_0 $mrclam --robot 1 --set fastslam.association=ml --set fastslam.id_weight=0
f_ml_2_0 $mrclam --robot 1 --set fastslam.association=ml --set fastslam.id_weight=0 --set fastslam.proposal=fastslam2
EOF
  IFS=_ read -r _ association proposal id_weight <<<"$label"
  [ "$association" = known ] && id_weight="-"
  printf '| %s | fastslam%s | %s | %s | %s | %s | %s |\n' "$association" "$proposal" "$id_weight" "$ate" "$lm" \
    "$count" "$([ "$association" = known ] && echo - || echo "$wrong")"
done

echo
echo "## FastSLAM 1.0 vs 2.0 (known association), $seeds seeds"
echo
echo "| data | particles | proposal | ATE m | landmark RMSE m |"
echo "|---|---|---|---|---|"
for particles in 10 30 100; do
  for proposal in 1 2; do
    echo "mrclam_${particles}_${proposal} $mrclam --robot 1 --set fastslam.particles=$particles --set fastslam.proposal=fastslam$proposal"
    echo "room_${particles}_${proposal} $room --set fastslam.particles=$particles --set fastslam.proposal=fastslam$proposal"
  done
done | runs | summarise | sort -t'|' -k1,1 -V >"$work/proposal.txt"
while IFS='|' read -r label n ate lm count wrong; do
  IFS=_ read -r data particles proposal <<<"$label"
  printf '| %s | %s | fastslam%s | %s | %s |\n' "$([ "$data" = room ] && echo "simulated room" || echo "MRCLAM robot 1")" \
    "$particles" "$proposal" "$ate" "$lm"
done <"$work/proposal.txt"

# The plot: ATE against particles (log scale), one line per data and proposal, as an SVG drawn to PNG.
awk -F'|' '
  BEGIN { w = 720; h = 400; left = 70; right = 220; top = 30; bottom = 50 }
  { split($1, p, "_"); split($3, a, " "); key = p[1] "_" p[3]; x[key, p[2]] = p[2]; y[key, p[2]] = a[1]
    if (a[1] > ymax) ymax = a[1] }
  function px(v) { return left + (log(v) - log(10)) / (log(100) - log(10)) * (w - left - right) }
  function py(v) { return h - bottom - v / top_value * (h - top - bottom) }
  END {
    top_value = (int(ymax * 10) + 1) / 10
    printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"13\">\n", w, h
    printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
    printf "<text x=\"%d\" y=\"18\">ATE (m) against particles, mean over seeds</text>\n", left
    for (t = 0; t <= top_value + 1e-9; t += top_value / 4) {
      printf "<line x1=\"%d\" x2=\"%d\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>", left, w - right, py(t), py(t)
      printf "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%.2f</text>\n", left - 6, py(t) + 4, t
    }
    split("10 30 100", ticks, " ")
    for (i = 1; i <= 3; ++i) printf "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%s</text>\n", px(ticks[i]), h - bottom + 20, ticks[i]
    printf "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">particles</text>\n", (left + w - right) / 2, h - 10
    split("mrclam_1 mrclam_2 room_1 room_2", keys, " ")
    split("#c0392b #e67e22 #2c3e50 #3498db", colours, " ")
    split("MRCLAM, FastSLAM 1.0|MRCLAM, FastSLAM 2.0|room, FastSLAM 1.0|room, FastSLAM 2.0", names, "|")
    for (k = 1; k <= 4; ++k) {
      points = ""
      for (i = 1; i <= 3; ++i) points = points sprintf("%.1f,%.1f ", px(ticks[i]), py(y[keys[k], ticks[i]]))
      printf "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2.5\" points=\"%s\"/>\n", colours[k], points
      printf "<line x1=\"%d\" x2=\"%d\" y1=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"2.5\"/>", w - right + 10, w - right + 30, top + 20 * k, top + 20 * k, colours[k]
      printf "<text x=\"%d\" y=\"%d\">%s</text>\n", w - right + 35, top + 20 * k + 4, names[k]
    }
    print "</svg>"
  }' "$work/proposal.txt" >"$work/proposal.svg"
mkdir -p "$(dirname "$png")"
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=720,400 \
  --screenshot="$png" "file://$work/proposal.svg" >/dev/null 2>&1
echo
echo "plot: $png"
