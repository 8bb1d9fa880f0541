/* jp-design's outputs; see designfiles.h. */
#include "designfiles.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "outfile.h"
#include "tables.h"

/* INI text: a value with no line break, no comment character and no
 * control byte (the aircraft as given is informational) */
static void ini_text(struct lbuf *w, const char *s)
{
    for (; *s; s++) {
        const unsigned char ch = (unsigned char)*s;
        const char c = ch < 0x20 || ch == 0x7f || ch == ';' || ch == '#' ? '_' : (char)ch;
        lb_put(w, &c, 1);
    }
}

static void ini_numbers(struct lbuf *w, const double *v, int n)
{
    for (int k = 0; k < n; k++) {
        lb_str(w, k ? ", " : "");
        lb_number17(w, v[k] + 0.0);
    }
    lb_put(w, "\n", 1);
}

void designfiles_controller(const struct cli *c, const struct jp_model *m, const struct design *d,
                            const struct jp_envelope_point *P, const struct point *pt, int np)
{
    const int nu_all = jp_model_nu(m);
    struct out o;
    struct lbuf wb, *w = &wb;
    lb_init(w, out_open(&o, c));
    lb_str(w, "; written by jp-design (jetpack " JP_VERSION "): LQR state feedback, u = u_trim - K "
              "(x - x_trim), SI units\n; weights:");
    for (int i = 0; i < d->n; i++)
        lb_printf(w, " Q.%s = %.17g", d->sname[i], d->qw[i]);
    for (int j = 0; j < d->m; j++)
        lb_printf(w, " R.%s = %.17g", d->uname[j], d->rw[j]);
    lb_str(w, "\n[controller]\ntype = state_feedback\naircraft = ");
    ini_text(w, c->aircraft);
    lb_str(w, "\nstates = ");
    for (int i = 0; i < d->ns; i++)
        lb_printf(w, "%s%s", i ? ", " : "", d->sname[i]);
    lb_str(w, "\ninputs = ");
    for (int c = 0; c < nu_all; c++)
        lb_printf(w, "%s%s", c ? ", " : "", jp_model_control_name(m, c));
    lb_put(w, "\n", 1);
    if (d->ncmd) {
        lb_str(w, "commands = ");
        for (int k = 0; k < d->ncmd; k++)
            lb_printf(w, "%s%s:%s", k ? ", " : "", d->sname[d->cmd_state[k]], d->cmd_name[k]);
        lb_put(w, "\n", 1);
    }
    if (d->nz) /* K's last column: the integral of (command - climb rate) */
        lb_str(w, "integrals = climb_rate\n");
    lb_str(w, "schedule = airspeed_mps\n");
    int num = 0;
    for (int k = 0; k < np; k++) {
        if (!pt[k].ok)
            continue;
        lb_printf(w, "\n[point %d]\nairspeed_mps = ", ++num);
        lb_number17(w, pt[k].V + 0.0);
        lb_str(w, "\nx_trim = ");
        double x[MAXN];
        for (int i = 0; i < d->ns; i++)
            x[i] = P[k].trim.x[d->xi[i]];
        ini_numbers(w, x, d->ns);
        lb_str(w, "u_trim = ");
        ini_numbers(w, P[k].trim.u, nu_all);
        for (int c = 0; c < nu_all; c++) {
            int j = 0;
            while (j < d->m && d->ui[j] != c)
                j++;
            double row[MAXN] = {0};
            if (j < d->m)
                memcpy(row, &pt[k].lqr.K[j * d->n], sizeof(double) * (size_t)d->n);
            lb_printf(w, "K.%s = ", jp_model_control_name(m, c));
            ini_numbers(w, row, d->n);
        }
    }
    lb_flush(w);
    if (out_commit(&o, c))
        exit(2);
}

/* a JSON number, null for NaN or an infinity */
static void jnum(struct lbuf *w, double v)
{
    if (isfinite(v))
        lb_g(w, v + 0.0, 17);
    else
        lb_str(w, "null");
}

static void jmatrix(struct lbuf *w, const char *key, const double *M, int rows, int cols)
{
    lb_printf(w, ",\n     \"%s\": [", key);
    for (int i = 0; i < rows; i++) {
        lb_str(w, i ? ", [" : "[");
        for (int j = 0; j < cols; j++) {
            lb_str(w, j ? ", " : "");
            if (isfinite(M[i * cols + j]))
                lb_number17(w, M[i * cols + j]);
            else
                lb_str(w, "null");
        }
        lb_put(w, "]", 1);
    }
    lb_put(w, "]", 1);
}

static void jnames(struct lbuf *w, const char *const *names, int n)
{
    lb_put(w, "[", 1);
    for (int k = 0; k < n; k++) {
        lb_str(w, k ? ", " : "");
        lb_json_string(w, names[k]);
    }
    lb_put(w, "]", 1);
}

void designfiles_json(FILE *fp, const struct jp_model *m, const char *model,
                      const struct design *d, const struct point *pt, int np)
{
    struct lbuf wb, *w = &wb;
    lb_init(w, fp);
    lb_str(w, "{\"aircraft\": ");
    lb_json_string(w, jp_model_params(m)->name);
    lb_str(w, ",\n \"model\": ");
    lb_json_string(w, model);
    if (d->nz) /* the last state, int_climb_rate: A's last row is -C of climb_rate */
        lb_str(w, ",\n \"integrals\": [\"climb_rate\"]");
    lb_str(w, ",\n \"state_ranges\": [");
    for (int i = 0; i < d->n; i++) {
        lb_str(w, i ? ", " : "");
        jnum(w, d->srange[i]);
    }
    lb_str(w, "],\n \"input_ranges\": [");
    for (int j = 0; j < d->m; j++) {
        lb_str(w, j ? ", " : "");
        jnum(w, d->urange[j]);
    }
    lb_str(w, "],\n \"points\": [");
    for (int k = 0; k < np; k++) {
        const struct point *p = &pt[k];
        const int n = d->n, nu = d->m;
        lb_str(w, k ? ",\n    {" : "\n    {");
        lb_str(w, "\"airspeed_mps\": ");
        jnum(w, p->V);
        lb_str(w, ", \"status\": ");
        lb_json_string(w, p->status);
        lb_str(w, ", \"reason\": ");
        lb_json_string(w, p->reason);
        lb_str(w, ", \"speed_mps\": ");
        jnum(w, p->speed);
        lb_str(w, ",\n     \"states\": ");
        jnames(w, d->sname, n);
        lb_str(w, ", \"inputs\": ");
        jnames(w, d->uname, nu);
        if (strcmp(p->status, "no_trim")) {
            jmatrix(w, "A", p->A, n, n);
            jmatrix(w, "B", p->B, n, nu);
            jmatrix(w, "Q", p->Q, n, n);
            jmatrix(w, "R", p->R, nu, nu);
        }
        if (p->ok) {
            jmatrix(w, "K", p->lqr.K, nu, n);
            jmatrix(w, "X", p->lqr.X, n, n);
            lb_str(w, ",\n     \"rcond\": ");
            jnum(w, p->lqr.rcond);
            lb_str(w, ", \"riccati_residual\": ");
            jnum(w, p->lqr.residual);
            lb_str(w, ",\n     \"eigenvalues\": [");
            for (int i = 0; i < n; i++) {
                lb_str(w, i ? ", {\"re\": " : "{\"re\": ");
                jnum(w, p->lqr.cl_re[i]);
                lb_str(w, ", \"im\": ");
                jnum(w, p->lqr.cl_im[i]);
                lb_put(w, "}", 1);
            }
            lb_str(w, "],\n     \"modes\": [");
            for (int q = 0; q < p->modes.n_modes; q++) {
                const struct jp_mode *md = &p->modes.mode[q];
                lb_str(w, q ? ", {\"name\": " : "{\"name\": ");
                lb_json_string(w, md->name);
                lb_str(w, ", \"re\": ");
                jnum(w, md->re);
                lb_str(w, ", \"im\": ");
                jnum(w, md->im);
                lb_str(w, ", \"damping\": ");
                jnum(w, md->d.damping);
                lb_str(w, ", \"wn_radps\": ");
                jnum(w, md->d.wn);
                lb_put(w, "}", 1);
            }
            lb_str(w, "],\n     \"margins\": [");
            for (int j = 0; j < nu; j++) {
                const struct jp_margins *g = &p->mg[j];
                lb_str(w, j ? ",\n       {\"input\": " : "\n       {\"input\": ");
                lb_json_string(w, d->uname[j]);
                const double v[6] = {g->gm_up_db, g->w_gm_up, g->gm_down_db, g->w_gm_down,
                                     g->pm_deg, g->w_pm};
                static const char *const keys[6] = {"gm_up_db", "gm_up_radps", "gm_down_db",
                                                    "gm_down_radps", "pm_deg", "pm_radps"};
                for (int q = 0; q < 6; q++) {
                    lb_printf(w, ", \"%s\": ", keys[q]);
                    jnum(w, p->mg_ok[j] ? v[q] : NAN);
                }
                lb_put(w, "}", 1);
            }
            lb_put(w, "]", 1);
        }
        lb_put(w, "}", 1);
    }
    lb_str(w, "]}\n");
    lb_flush(w);
}

void designfiles_report(FILE *fp, const struct jp_model *m, const struct design *d,
                        const struct point *pt, int np)
{
    fprintf(fp, "== %s: LQR design over", jp_model_params(m)->name);
    for (int i = 0; i < d->n; i++)
        fprintf(fp, " %s", d->sname[i]);
    fputs(" (u = u_trim - K (x - x_trim), SI units)\n   weights (Bryson's rule 1/range^2 "
          "unless given):\n", fp);
    for (int i = 0; i < d->n; i++)
        if (d->qgiven[i])
            fprintf(fp, "   Q %-10s %-12.6g (given)\n", d->sname[i], d->qw[i]);
        else
            fprintf(fp, "   Q %-10s %-12.6g (range %g %s)\n", d->sname[i], d->qw[i],
                    d->srange[i], d->sunit[i]);
    for (int j = 0; j < d->m; j++)
        if (d->rgiven[j])
            fprintf(fp, "   R %-10s %-12.6g (given)\n", d->uname[j], d->rw[j]);
        else
            fprintf(fp, "   R %-10s %-12.6g (range %g %s)\n", d->uname[j], d->rw[j],
                    d->urange[j], d->uunit[j]);
    fputc('\n', fp);
    const char *kcols[MAXN + 1];
    int ktext[MAXN + 1] = {1};
    kcols[0] = "input";
    for (int i = 0; i < d->n; i++)
        kcols[i + 1] = d->sname[i];
    static const char *const mcols[] = {"mode", "kind", "re_1ps", "im_radps", "damping",
                                        "wn_radps", "t_half_s"};
    static const int mtext[] = {1, 1, 0, 0, 0, 0, 0};
    static const char *const gcols[] = {"input", "gm_up_db", "gm_up_radps", "gm_down_db",
                                        "gm_down_radps", "pm_deg", "pm_radps"};
    static const int gtext[] = {1, 0, 0, 0, 0, 0, 0};
    for (int k = 0; k < np; k++) {
        const struct point *p = &pt[k];
        fprintf(fp, "== airspeed %.6g m/s: %s\n", p->V, p->reason);
        if (!p->ok) {
            fputc('\n', fp);
            continue;
        }
        struct table *tk = table_new(d->n + 1, kcols, ktext);
        for (int j = 0; j < d->m; j++) {
            const char *tx[MAXN + 1] = {d->uname[j]};
            double v[MAXN + 1] = {0};
            memcpy(v + 1, &p->lqr.K[j * d->n], sizeof(double) * (size_t)d->n);
            table_row(tk, v, tx);
        }
        fputs("   gain K:\n", fp);
        table_print(tk, FMT_TABLE, fp);
        table_free(tk);
        struct table *tm = table_new(7, mcols, mtext);
        for (int q = 0; q < p->modes.n_modes; q++) {
            const struct jp_mode *md = &p->modes.mode[q];
            const double v[7] = {0, 0, md->re, md->im, md->d.damping, md->d.wn, md->d.t_half};
            const char *tx[7] = {md->name, jp_mode_kind(md->re, md->im)};
            table_row(tm, v, tx);
        }
        fputs("   closed-loop modes:\n", fp);
        table_print(tm, FMT_TABLE, fp);
        table_free(tm);
        struct table *tg = table_new(7, gcols, gtext);
        for (int j = 0; j < d->m; j++) {
            const struct jp_margins *g = &p->mg[j];
            const double v[7] = {0, g->gm_up_db, g->w_gm_up, g->gm_down_db, g->w_gm_down,
                                 g->pm_deg, g->w_pm};
            const char *tx[7] = {d->uname[j]};
            table_row(tg, v, tx);
        }
        fputs("   margins (the loop broken at each plant input, the others closed):\n", fp);
        table_print(tg, FMT_TABLE, fp);
        table_free(tg);
        fputc('\n', fp);
    }
}

