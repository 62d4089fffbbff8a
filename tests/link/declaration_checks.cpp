// The checks of a message declaration (messages.hpp) fire: compiled with -DBROKEN=n this file
// must fail with that check's message (CTest link.DeclarationChecks.*); with BROKEN=0 it compiles.
#include "microrov/link/messages.hpp"

#ifndef BROKEN
#define BROKEN 0
#endif

namespace link = microrov::link;

#if BROKEN == 1  // a uint8_t before a float among the base fields
#define MICROROV_LINK_CHECKED(BASE, EXT) BASE(uint8_t, a, 0) BASE(float, b, 0.0f) EXT(uint16_t, c, 0)
#elif BROKEN == 4  // a type MAVLink's wire format has, but not this library (nor the AVR's double)
#define MICROROV_LINK_CHECKED(BASE, EXT) BASE(double, b, 0.0) BASE(uint8_t, a, 0) EXT(uint16_t, c, 0)
#else
#define MICROROV_LINK_CHECKED(BASE, EXT) BASE(float, b, 0.0f) BASE(uint8_t, a, 0) EXT(uint16_t, c, 0)
#endif

constexpr uint8_t xml_base_length = BROKEN == 2 ? 6 : 5;  // 2: one more than the base fields
constexpr uint8_t xml_length = BROKEN == 3 ? 6 : 7;       // 3: one less than with the extension

struct Checked : link::MessageInfo<1000, 0, xml_base_length, xml_length, MICROROV_LINK_LENGTHS(MICROROV_LINK_CHECKED)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_CHECKED)
};

uint8_t pack_checked(uint8_t* payload);
uint8_t pack_checked(uint8_t* payload) { return Checked{}.pack(payload); }
