// The ATmega328P hardware behind the vehicle logic. Pin and timer assignments are in
// docs/firmware.md ("Hardware contract"); each function's file says why it is done that way.
#ifndef MICROROV_FW_AVR_HAL_HPP
#define MICROROV_FW_AVR_HAL_HPP

#include <stdint.h>

#include "../logic/servo.hpp"
#include "microrov/control/mimo_controller.hpp"

namespace microrov {
namespace fw {
namespace hal {

// uart.cpp: USART0, 115200 8N1, interrupt-driven receive and transmit rings.
void uart_init();
bool uart_read(uint8_t& byte);
void uart_write(const uint8_t* data, uint16_t n);
uint8_t uart_rx_overruns();

// twi.cpp: I2C master at 400 kHz, every wait bounded; false on NACK, bus error or timeout.
void twi_init();
bool twi_write(uint8_t addr, const uint8_t* data, uint8_t n);
bool twi_read(uint8_t addr, uint8_t* data, uint8_t n);
bool twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value);
bool twi_read_regs(uint8_t addr, uint8_t reg, uint8_t* data, uint8_t n);

// pwm.cpp: three thruster channels, H-bridges (PWM + direction pin each, from reset) or servo
// pulses for ESCs; pwm_configure switches between them.
void pwm_init();
void pwm_configure(const ServoConfig& c);
void pwm_write(const control::ThrusterCommands<float>& u);

// tick.cpp: Timer2 at 1 kHz; the control tick every period_ms.
void tick_init(uint16_t period_ms);
void tick_period(uint16_t period_ms);  // takes effect from the next tick
uint32_t millis();
bool tick_due();  // true once per period (clears the flag)

// system.cpp: reset cause, watchdog, step marker pin, delays that keep the watchdog fed.
uint8_t reset_cause();  // MCUSR as found at reset
void watchdog_enable();
void watchdog_pet();
void marker_init();
void marker(bool on);
void delay_ms(uint16_t ms);

// adc.cpp: the turbidity sensor on ADC0 (PC0) against AVcc (5 V); one conversion, 0..1023.
void adc_init();
uint16_t adc_read();

// eeprom.cpp
void eeprom_read(uint16_t addr, uint8_t* data, uint16_t n);

}  // namespace hal
}  // namespace fw
}  // namespace microrov

#endif
