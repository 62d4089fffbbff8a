#!/usr/bin/env bash
# Draws the vehicle's wiring (docs/hardware.md) as docs/img/hardware.svg: the boards as boxes,
# each wire with the pins at its ends. Plain SVG written by hand-placed coordinates, so the
# drawing needs nothing beyond bash.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/img/hardware.svg

box() {  # x y w h fill title [line...]
  local x=$1 y=$2 w=$3 h=$4 fill=$5 title=$6
  shift 6
  printf '<rect x="%d" y="%d" width="%d" height="%d" rx="6" fill="%s" stroke="#333"/>\n' "$x" "$y" "$w" "$h" "$fill"
  printf '<text x="%d" y="%d" class="t">%s</text>\n' $((x + 8)) $((y + 18)) "$title"
  local k=0 line
  for line in "$@"; do
    printf '<text x="%d" y="%d">%s</text>\n' $((x + 8)) $((y + 36 + 15 * k)) "$line"
    k=$((k + 1))
  done
}
wire() {  # x1 y1 x2 y2 colour label [dashed]
  local dash=""
  [ "${7:-}" = dashed ] && dash=' stroke-dasharray="6 4"'
  printf '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"%s/>\n' "$1" "$2" "$3" "$4" "$5" "$dash"
  printf '<text x="%d" y="%d" class="w">%s</text>\n' $((($1 + $3) / 2 + 4)) $((($2 + $4) / 2 - 4)) "$6"
}

{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="640" viewBox="0 0 1000 640" font-family="sans-serif" font-size="12">'
  echo '<style>.t{font-weight:bold;font-size:13px}.w{fill:#444;font-size:11px}</style>'
  echo '<rect width="1000" height="640" fill="white"/>'
  echo '<text x="20" y="28" class="t" font-size="16">microrov wiring (docs/hardware.md)</text>'
  # Topside and the tether.
  box 20 60 170 80 '#eef' 'ground station' 'USB to RS-422 adapter' 'microrov station --port'
  wire 190 90 330 90 '#06c' 'TX pair'
  wire 190 115 330 115 '#06c' 'RX pair'
  wire 190 135 330 135 '#666' 'ground pair' dashed
  box 330 60 190 95 '#def' 'RS-422 transceiver' 'full duplex, no direction pin' '120 ohm across each receiver' 'D0 (PD0) RO, D1 (PD1) DI'
  # The MCU.
  box 330 210 270 230 '#ffd' 'ATmega328P, 16 MHz, 5 V (Uno/Nano)' \
    'D0 PD0 RXD, D1 PD1 TXD: tether' \
    'A4 PC4 SDA, A5 PC5 SCL: I2C 400 kHz' \
    'A0 PC0 ADC0: turbidity 0..5 V' \
    'D9 PB1 OC1A, D8 PB0: vertical' \
    'D6 PD6 OC0A, D7 PD7: left' \
    'D5 PD5 OC0B, D4 PD4: right' \
    'H-bridge: PWM + direction' \
    'servo (THR_MODE 1): D9 D6 D5' \
    '  1100..1900 us at 50..400 Hz' \
    '  direction pins unused' \
    'GND: star point at the battery'
  wire 425 155 425 210 '#06c' 'UART 115200 8N1'
  # I2C side.
  box 20 230 200 95 '#efe' 'level shifter (BSS138)' '5 V side: 2.2 k to 5 V' '3.3 V side: 2.2 k to 3.3 V' 'SDA, SCL both ways'
  wire 220 270 330 270 '#090' 'I2C 5 V'
  box 20 370 200 70 '#efe' 'MS5837-30BA at 0x76' '3.3 V only (max 3.6 V)' 'depth, in the housing port'
  box 20 460 200 70 '#efe' 'MPU-6050 at 0x68' 'AD0 to GND' 'gyro z: yaw rate'
  wire 220 300 245 300 '#090' ''
  wire 220 405 245 405 '#090' ''
  wire 220 495 245 495 '#090' ''
  wire 245 300 245 495 '#090' 'I2C 3.3 V'
  box 20 560 200 60 '#efe' '3.3 V LDO' 'from 5 V: sensors, shifter LV'
  box 330 480 270 60 '#fde' 'turbidity sensor' 'analog out to A0 (PC0), 5 V supply'
  wire 465 440 465 480 '#c60' 'A0'
  # Thrusters and power.
  box 680 200 300 110 '#fee' 'thruster drivers (x3)' 'H-bridges: PWM + DIR (logic 5 V)' 'or ESCs: signal + GND only' '(BEC +5 V left unconnected)' 'V: D9/D8  L: D6/D7  R: D5/D4'
  wire 600 255 680 255 '#c00' ''
  box 680 360 300 95 '#fee' 'battery 12..16 V (3S/4S)' 'fuse, then the thruster drivers' 'buck 12 V to 5 V, 1 A: MCU, sensors' 'grounds meet at the battery minus'
  wire 830 310 830 360 '#c00' 'thruster power'
  wire 680 420 600 420 '#c00' ''
  box 680 500 300 80 '#fee' 'thrusters' 'vertical: + pushes down' 'left, right: + pushes forward' 'reverse by SRV_REV_* (ESC)'
  wire 830 455 830 500 '#c00' 'motor leads'
  echo '</svg>'
} >"$out"
echo "wrote $out"
