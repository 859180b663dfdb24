/* sf_clock: a monotonic clock for wall times (steps, frames, batches). */
#ifndef SF_CLOCK_H
#define SF_CLOCK_H

#include "sf_api.h"

SF_API_BEGIN

/* Seconds since an arbitrary start, never going back. */
double sf_seconds_now(void);

SF_API_END

#endif
