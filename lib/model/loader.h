/* The aircraft-file loader's state, shared by aircraft.c (the INI file,
 * the twin form, overrides, validation) and aircraft_layout.c (an
 * explicit layout's sections).  Internal. */
#ifndef JETPACK_LOADER_H
#define JETPACK_LOADER_H

#include <stdio.h>

#include "jetpack/params.h"
#include "params_table.h"

#define JP_LOADER_MAX_SECTIONS 128
#define JP_LOADER_MAX_LKEYS 24 /* rows of jp_ltable per owner, at most */

/* One "key = value" line of the file, kept until the form is known. */
struct jp_entry {
    int sec;              /* index of its section header, -1 before any */
    char key[64];
    char *value;
    int line;
};

struct jp_loader {
    const char *file;     /* name used in messages */
    struct jp_params p;
    /* where each table row was last set: source name and line (0: unset) */
    const char *src[64];
    int line[64];
    int n_list[64];       /* list lengths as read, per row */
    int points_reset;     /* a --set of gear.point replaces the file's points */
    /* section headers seen: name and line */
    char sec_name[JP_LOADER_MAX_SECTIONS][64];
    int sec_line[JP_LOADER_MAX_SECTIONS];
    int n_sec;
    int cur_line;         /* line being parsed (reader) */
    char *line_buf;       /* the whole line (getline) */
    int rejected;         /* lines the reader could not pass on */
    size_t line_cap;
    FILE *fp;
    struct jp_entry *ent; /* the file's entries, in order */
    int n_ent, cap_ent;
    int explicit_form;    /* the file has [duct.NAME], [engine.NAME], [controls] or [mixer] */
    int explicit_line;    /* the line of the first such section */
    /* an explicit layout as read: per owner (enum jp_lowner) and instance,
     * the section's line, each key's source and line, list lengths and
     * the names of referenced instances */
    int inst_line[3][JP_MAX_VANES];
    const char *key_src[3][JP_MAX_VANES][JP_LOADER_MAX_LKEYS];
    int key_line[3][JP_MAX_VANES][JP_LOADER_MAX_LKEYS];
    int key_n[3][JP_MAX_VANES][JP_LOADER_MAX_LKEYS];
    char ref[3][JP_MAX_VANES][JP_NAME_LEN];
    const char *ctl_src[JP_MAX_CONTROLS];
    int ctl_line[JP_MAX_CONTROLS];
    const char *mix_src[JP_MAX_MIX];
    int controls_line, mixer_line, vanes_line;
    int nerr;
    char *err;
    size_t errlen, errused;
};

void jp_loader_report(struct jp_loader *L, const char *src, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* decimal numbers, comma-separated: the count, -1 (bad token in bad) or -2 (more than cap) */
int jp_loader_numbers(const char *value, double *out, int cap, char *bad, size_t badlen);
int jp_loader_bool(const char *value); /* 1, 0, or -1 for neither */
/* The numbers of a value of a key of this kind (enum jp_pkind: one
 * number, a boolean as 0 or 1, x, y, z, two tilt angles, a list) into v:
 * their count, or -1 with the error reported as "LABEL: expected ...". */
int jp_loader_values(struct jp_loader *L, const char *src, int line, const char *label,
                     int kind, const char *unit, const char *value, double *v);
/* appends an item (printf-formatted) to the comma-separated list in out
 * (n bytes, NUL-terminated), cut where it is full: for messages */
void jp_loader_list_add(char *out, size_t n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
int jp_loader_decimal(const char *tok, double *v); /* one decimal number: 0, -1 (not one), -2 (it overflows) */
/* a key of a twin-form or common section, by the parameter table */
void jp_loader_entry(struct jp_loader *L, const char *src, int line, const char *section,
                     const char *name, const char *value);

/* aircraft_layout.c: the explicit form, after the file is read. */
void jp_layout_read(struct jp_loader *L);
/* "duct.NAME.key=value", "mixer.ROW=..." or "controls.NAME=...": 1 if the
 * name is one of the layout's whole keys (applied, errors reported), else 0 */
int jp_layout_set(struct jp_loader *L, const char *src, const char *name, const char *value);
/* the source and line of a validation key of the layout ("duct.NAME.axis",
 * "mixer.ROW", ...): 1 if found */
int jp_layout_key_line(const struct jp_loader *L, const char *key, const char **src, int *line,
                       char *label, size_t labellen);

#endif
