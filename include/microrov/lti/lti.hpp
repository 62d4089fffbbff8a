// Umbrella header of the lti library.
#pragma once

#include "microrov/lti/discretize.hpp"
#include "microrov/lti/error_integrals.hpp"
#include "microrov/lti/frequency_response.hpp"
#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/margin.hpp"
#include "microrov/lti/minreal.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/lti/polynomial.hpp"
#include "microrov/lti/rlocus.hpp"
#include "microrov/lti/state_space.hpp"
#include "microrov/lti/step_info.hpp"
#include "microrov/lti/time_response.hpp"
#include "microrov/lti/transfer_function.hpp"
