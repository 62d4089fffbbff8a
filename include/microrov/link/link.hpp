// The whole link library: MAVLink v2 framing, the message subset, the decoder, loss statistics.
#ifndef MICROROV_LINK_LINK_HPP
#define MICROROV_LINK_LINK_HPP

#include "microrov/link/crc.hpp"
#include "microrov/link/decoder.hpp"
#include "microrov/link/frame.hpp"
#include "microrov/link/link_stats.hpp"
#include "microrov/link/messages.hpp"
#include "microrov/link/wire.hpp"

#endif
