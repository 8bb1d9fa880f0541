/* Named parameter access, by the aircraft-file names.
 *
 * A name is "section.key" for a number ("mass.mass", "engine.power_max"),
 * "section.key.x|y|z" for a vector component ("duct.position.z"),
 * "section.key.N" for element N (from 0) of a list ("vanes.cl.3"),
 * "gear.point.N.x|y|z" for a gear point, and booleans read 0 or 1
 * ("duct.local_velocity").  Values are in the aircraft file's units:
 * SI, except angles, which are in degrees ("vanes.max_deflection",
 * "vanes.deflection.N").  This is the one place where they are converted.
 */
#ifndef JETPACK_PARAMS_H
#define JETPACK_PARAMS_H

#include <stddef.h>

#include "jetpack/export.h"
#include "jetpack/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads a parameter of p.  Returns JP_OK or JP_ENOTFOUND. */
JP_API int jp_params_get(const struct jp_params *p, const char *name, double *value);

/* Writes a parameter of p without validating the whole set (see
 * jp_params_validate).  Returns JP_OK, JP_ENOTFOUND, or JP_EPARAM for a
 * non-finite value or an index out of range; err says why. */
JP_API int jp_params_set(struct jp_params *p, const char *name, double value,
                         char *err, size_t errlen);

/* The unit of a parameter in the aircraft file ("m", "m^2", "deg", "-",
 * ...; "" for a boolean), or NULL for an unknown name. */
JP_API const char *jp_params_unit(const char *name);

/* The plausible range [lo, hi] of a numeric parameter, in the aircraft
 * file's units (degrees for angles), that jp_params_validate enforces:
 * wide enough for any ducted-fan VTOL aircraft from a 1 kg model to a 10 t
 * aircraft (doc/aircraft-files.md lists them).  Returns JP_OK, or JP_ENOTFOUND
 * for an unknown name or one without a range (text, booleans). */
JP_API int jp_params_range(const char *name, double *lo, double *hi);

/* Reads a parameter of a model. */
JP_API int jp_param_get(const struct jp_model *m, const char *name, double *value);

/* Sets a parameter of a model, validates the result and recomputes every
 * derived quantity.  On failure the model is unchanged and err says why
 * (for JP_ENOTFOUND, with the closest valid names). */
JP_API int jp_param_set(struct jp_model *m, const char *name, double value,
                        char *err, size_t errlen);

/* Checks that the parameters are physical.  On failure returns JP_EPARAM,
 * sets *key to the "section.key" at fault and writes what was expected. */
JP_API int jp_params_validate(const struct jp_params *p, const char **key,
                              char *err, size_t errlen);

/* The scalar parameter names of p (lists and gear points expanded to
 * their current lengths), for listings and suggestions.  Returns the
 * count (all of them, whatever cap and buflen); writes names[i] for every
 * i < cap below the count: a pointer into buf (which holds buflen bytes),
 * or NULL from the first name that does not fit in buf on. */
JP_API int jp_params_names(const struct jp_params *p, const char **names, int cap,
                           char *buf, size_t buflen);

/* Writes to out up to n names close to name (edit distance), for an
 * "unknown parameter" message. */
JP_API void jp_params_suggest(const struct jp_params *p, const char *name,
                              char *out, size_t outlen);

#ifdef __cplusplus
}
#endif

#endif
