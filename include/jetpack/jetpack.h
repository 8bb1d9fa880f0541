/* Umbrella header of libjetpack: the twin ducted-fan jetpack model. */
#ifndef JETPACK_JETPACK_H
#define JETPACK_JETPACK_H

#include "jetpack/export.h"
#include "jetpack/model.h"
#include "jetpack/params.h"
#include "jetpack/aircraft.h"
#include "jetpack/duct.h"
#include "jetpack/trim.h"
#include "jetpack/linear.h"
#include "jetpack/modes.h"
#include "jetpack/envelope.h"
#include "jetpack/derivatives.h"
#include "jetpack/sweep.h"
#include "jetpack/control.h"
#include "jetpack/statefb.h"
#include "jetpack/sim.h"
#include "jetpack/identify.h"
#include "jetpack/freq.h"
#include "jetpack/hq.h"
#include "jetpack/hq_criteria.h"
#include "jetpack/lqr.h"

#endif
