/* The parameter table shared by params.c and aircraft.c (internal). */
#ifndef JETPACK_PARAMS_TABLE_H
#define JETPACK_PARAMS_TABLE_H

#include <stddef.h>

#include "jetpack/model.h"

enum jp_pkind {
    JP_K_STR,      /* text */
    JP_K_NUM,      /* number, SI */
    JP_K_DEG,      /* angle: degrees in the file, radians inside */
    JP_K_VEC,      /* x, y, z */
    JP_K_BOOL,     /* true/false, stored as int */
    JP_K_LIST,     /* comma-separated numbers, n_table of them */
    JP_K_LIST_DEG, /* the same, in degrees */
    JP_K_POINTS,   /* repeated key, one x, y, z per line, n_gear of them */
    JP_K_REF,      /* the name of another section's instance (layout keys) */
    JP_K_TILT      /* two angles in degrees that give a duct's axis (file only) */
};

struct jp_pdesc {
    const char *section;
    const char *key;
    int kind;
    size_t offset;
    const char *unit;
    const char *what;
    /* the plausible range, in the file's units (degrees for angles), wide
     * enough for any ducted-fan VTOL from a 1 kg model to a 10 t aircraft;
     * lo = hi = 0 for text and booleans */
    double lo, hi;
};

extern const struct jp_pdesc jp_ptable[];
extern const int jp_ptable_n;
extern const char *const jp_psections[];
extern const int jp_psections_n;

double *jp_pfield(struct jp_params *p, const struct jp_pdesc *d);
int jp_pdesc_find(const char *section, const char *key);
/* Whether x (file units) lies in row d's range; if not, 1 and the message
 * (which: " (x component)" or "" ...). */
int jp_out_of_range(const struct jp_pdesc *d, double x, const char *which, char *err,
                    size_t errlen);
/* A value for a parameter of this kind: finite, and 0 or 1 for a boolean;
 * JP_OK or JP_EPARAM with the message. */
int jp_param_value_check(const char *name, int kind, double value, char *err, size_t errlen);
/* The sections only the twin form reads ([engine], [duct], [vanes],
 * [vane.roll|pitch|yaw]). */
int jp_twin_only(const char *section);
/* A row only the twin form has: of those sections, all but
 * duct.local_velocity (which an explicit layout's [duct] holds too). */
int jp_pdesc_twin_only(const struct jp_pdesc *d);

/* The keys of an explicit layout's sections (layout_params.c). */
enum jp_lowner { JP_LO_DUCT, JP_LO_ENGINE, JP_LO_VANE };
struct jp_ldesc {
    int owner;          /* enum jp_lowner: [duct.NAME], [engine.NAME], [vane.NAME] */
    const char *key;
    int kind;           /* enum jp_pkind */
    size_t offset;      /* in struct jp_duct_def, jp_engine_def or jp_vane_def */
    const char *unit;
    const char *what;
    const char *range;  /* "section.key" of the jp_ptable row whose range applies, or NULL */
    int required;       /* 1 required, 0 optional, 2 the vane's own table: all or none */
};
extern const struct jp_ldesc jp_ltable[];
extern const int jp_ltable_n;
extern const char *const jp_lowner_name[3]; /* "duct", "engine", "vane" */
int jp_ldesc_find(int owner, const char *key);
int jp_ldesc_range(const struct jp_ldesc *d, double *lo, double *hi);
int jp_layout_count(const struct jp_layout *L, int owner);
const char *jp_layout_name(const struct jp_layout *L, int owner, int i);
int jp_layout_find(const struct jp_layout *L, int owner, const char *name);
void *jp_layout_item(struct jp_layout *L, int owner, int i);
int jp_layout_validate(const struct jp_layout *L, const char **key, char *err, size_t errlen);
/* named access to "duct.NAME.position.z" and the like (JP_ENOTFOUND if the
 * name is not one of L's) */
int jp_layout_param_get(const struct jp_layout *L, const char *name, double *value);
int jp_layout_param_set(struct jp_layout *L, const char *name, double value, char *err,
                        size_t errlen);
const char *jp_layout_param_unit(const char *name);
int jp_layout_param_range(const char *name, double *lo, double *hi);
typedef void (*jp_name_sink)(void *ctx, const char *name);
int jp_layout_param_names(const struct jp_layout *L, jp_name_sink emit, void *ctx);

#endif
