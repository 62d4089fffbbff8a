#!/usr/bin/env bash
# The firmware's resource budget on the ATmega328P: flash (text + data) <= 28672 B (32 KB less
# Optiboot's 512 B and 3.5 KB kept free), RAM (data + bss) <= 1536 B (2 KB less 512 B of stack),
# and the worst control step <= 4000 cycles as measured by `microrov fil` (Scenarios I and II, GPIOR0 probe) and by `microrov station --fil` on surge legs. Builds nothing; exits 1 over budget, 2 when
# the build lacks the firmware or microrov. CTest runs it as firmware.BudgetWithCycles.
#   bench/firmware_budget.sh [BUILD_DIR] [FIRMWARE_ELF]   (default build/release)
set -euo pipefail

build=${1:-build/release}
elf=${2:-$build/firmware/microrov_fw.elf}
microrov=$build/apps/microrov/microrov
flash_max=28672
ram_max=1536
step_max=4000
duration=${FIRMWARE_BUDGET_DURATION:-20}

[ -f "$elf" ] || { echo "firmware_budget: $elf: no such file (build the firmware target)" >&2; exit 2; }
[ -x "$microrov" ] || { echo "firmware_budget: $microrov: no such program (build the microrov target)" >&2; exit 2; }
command -v avr-size >/dev/null || { echo "firmware_budget: avr-size not found (gcc-avr/binutils-avr)" >&2; exit 2; }

read -r text data bss _ < <(avr-size "$elf" | awk 'NR == 2 { print $1, $2, $3 }')
flash=$((text + data))
ram=$((data + bss))

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The worst case: both scenarios with a tuned controller (MPRL gains on the identified models)
# and the heave->yaw feed-forward on, whose multiply the paper's controller does not pay.
controller=(--heave-pi 750.85,188.51 --yaw-pi 147.80,46.61 --heave-to-yaw-ff -0.1016)
step_worst=0 step_sum=0 steps=0 speeds=""
# Adds one run's "... max N cycles, mean M (K steps) ..." to the worst step and the mean.
add_steps() {
  local worst mean n
  worst=$(sed -E 's/.*max ([0-9]+) cycles.*/\1/' <<<"$1")
  mean=$(sed -E 's/.*mean ([0-9]+) .*/\1/' <<<"$1")
  n=$(sed -E 's/.*\(([0-9]+) steps\).*/\1/' <<<"$1")
  [[ "$worst" =~ ^[0-9]+$ && "$mean" =~ ^[0-9]+$ && "$n" =~ ^[0-9]+$ ]] ||
    { echo "firmware_budget: cannot read the cycle counts from: $1" >&2; exit 2; }
  [ "$worst" -gt "$step_worst" ] && step_worst=$worst
  step_sum=$((step_sum + mean * n))
  steps=$((steps + n))
}
for scenario in 1 2; do
  if ! "$microrov" fil --scenario $scenario --duration "$duration" --elf "$elf" "${controller[@]}" \
      --out "$tmp/fil$scenario.csv" >"$tmp/fil.out" 2>&1; then
    echo "firmware_budget: microrov fil --scenario $scenario failed:" >&2
    cat "$tmp/fil.out" >&2
    exit 2
  fi
  # "emulator: S emulated s per wall s; control step: max N cycles, mean M (K steps)"
  line=$(grep '^emulator:' "$tmp/fil.out")
  add_steps "$line"
  speeds="$speeds $(sed -E 's/^emulator: ([0-9.]+) emulated.*/\1/' <<<"$line")x"
done
# And a survey: surge legs through the ground station (MANUAL_CONTROL x mixed with the yaw loop).
survey=$(dirname "$0")/firmware_budget_survey.toml
if ! "$microrov" station --fil --elf "$elf" --mission "$survey" --log "$tmp/logs" >"$tmp/station.out" 2>&1; then
  echo "firmware_budget: microrov station --fil --mission $survey failed:" >&2
  cat "$tmp/station.out" >&2
  exit 2
fi
# "firmware: control step max N cycles, mean M (K steps); R resets"
line=$(grep '^firmware: control step' "$tmp/station.out") ||
  { echo "firmware_budget: no control-step line from microrov station:" >&2; cat "$tmp/station.out" >&2; exit 2; }
add_steps "$line"
step_mean=$((step_sum / steps))

pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", 100 * a / b }'; }
status=0
report() {  # name value limit unit
  local verdict=ok
  if [ "$2" -gt "$3" ]; then verdict="OVER BUDGET"; status=1; fi
  printf '%-18s %7s %-6s of %6s (%5s%%)  %s\n' "$1" "$2" "$4" "$3" "$(pct "$2" "$3")" "$verdict"
}
echo "firmware: $elf"
report "flash (text+data)" "$flash" "$flash_max" B
report "RAM (data+bss)" "$ram" "$ram_max" B
report "control step max" "$step_worst" "$step_max" cycles
echo "control step mean: $step_mean cycles over $steps steps (${duration} s of Scenarios I and II, emulator at${speeds} real time; and $(basename "$survey"))"
exit $status
