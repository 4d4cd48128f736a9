/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Applies the exported C header (included as "tensorcal_cal.h") to a raw log and compares
 * each corrected component with the log `tensorcal-cli apply` wrote. Both logs are tensorcal
 * log v1 files with the same rows; columns are found by name. Prints the largest relative
 * differences and the number of values compared; exit 1 unless the double arrays reproduce
 * every component to 1e-9 relative and the float twins to 1e-6 of the field magnitude.
 * Temperature terms: corrected = (P + P_temp dT) m + Q + Q_temp dT with dT = T - T_ref, T
 * from the row's temp<i>_C (or temp_C) cell; a row whose temperature is needed and empty is
 * skipped. Only the double arrays carry temperature terms: the float check is skipped then. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tensorcal_cal.h"

#define MAX_CELLS 64
#define MAX_LINE 4096

/* Splits `line` at commas in place; returns the number of cells. */
static int split(char* line, char** cells) {
    int n = 0;
    char* p = line;
    line[strcspn(line, "\r\n")] = '\0';
    cells[n++] = p;
    while ((p = strchr(p, ',')) != NULL && n < MAX_CELLS) {
        *p++ = '\0';
        cells[n++] = p;
    }
    return n;
}

/* Next data line (skips '#' lines); 0 at the end. */
static int next_row(FILE* f, char* buf) {
    while (fgets(buf, MAX_LINE, f))
        if (buf[0] != '#' && buf[0] != '\n') return 1;
    return 0;
}

/* Cell index of `name` in the header's cells, or -1. */
static int find_cell(char** cells, int n, const char* name) {
    int k;
    for (k = 0; k < n; ++k)
        if (strcmp(cells[k], name) == 0) return k;
    return -1;
}

/* column[s][a]: cell index of b<s+1><axis a>, from the header row; temp[s]: of temp<s+1>_C,
 * else temp_C, else -1 (temp may be NULL). */
static int find_columns(FILE* f, int column[][3], int* temp, int sensors) {
    char buf[MAX_LINE];
    char* cells[MAX_CELLS];
    int n, k, s, a;
    if (!next_row(f, buf)) return 0;
    n = split(buf, cells);
    for (s = 0; s < sensors; ++s)
        for (a = 0; a < 3; ++a) {
            char name[24];
            snprintf(name, sizeof name, "b%d%c", s + 1, "xyz"[a]);
            column[s][a] = -1;
            for (k = 0; k < n; ++k)
                if (strcmp(cells[k], name) == 0) column[s][a] = k;
            if (column[s][a] < 0) return 0;
        }
    for (s = 0; temp && s < sensors; ++s) {
        char name[24]; /* "temp" + any int + "_C" + NUL: at most 17 */
        snprintf(name, sizeof name, "temp%d_C", s + 1);
        temp[s] = find_cell(cells, n, name);
        if (temp[s] < 0) temp[s] = find_cell(cells, n, "temp_C");
    }
    return 1;
}

int main(int argc, char** argv) {
    FILE *raw, *corrected;
    char rbuf[MAX_LINE], cbuf[MAX_LINE];
    char *rc[MAX_CELLS], *cc[MAX_CELLS];
    int rcol[TENSORCAL_SENSOR_COUNT][3], ccol[TENSORCAL_SENSOR_COUNT][3];
    int rtemp[TENSORCAL_SENSOR_COUNT];
    double worst = 0.0, worst_f = 0.0;
    long compared = 0;
    int s, a, k;
    if (argc != 3) {
        fprintf(stderr, "usage: %s RAW.csv CORRECTED.csv\n", argv[0]);
        return 2;
    }
    raw = fopen(argv[1], "r");
    corrected = fopen(argv[2], "r");
    if (!raw || !corrected) {
        fprintf(stderr, "cannot open the logs\n");
        return 2;
    }
    if (!find_columns(raw, rcol, rtemp, tensorcal_sensor_count) ||
        !find_columns(corrected, ccol, NULL, tensorcal_sensor_count)) {
        fprintf(stderr, "missing b<i><axis> columns\n");
        return 2;
    }
    while (next_row(raw, rbuf)) {
        if (!next_row(corrected, cbuf)) {
            fprintf(stderr, "the corrected log has fewer rows\n");
            return 1;
        }
        split(rbuf, rc);
        split(cbuf, cc);
        for (s = 0; s < tensorcal_sensor_count; ++s) {
            double m[3], dT = 0.0;
            float mf[3];
            if (rc[rcol[s][0]][0] == '\0') continue; /* not measured */
            if (TENSORCAL_HAS_TEMPERATURE) {
                if (rtemp[s] < 0 || rc[rtemp[s]][0] == '\0') continue;
                dT = strtod(rc[rtemp[s]], NULL) - tensorcal_temp_ref_C;
            }
            for (a = 0; a < 3; ++a) {
                m[a] = strtod(rc[rcol[s][a]], NULL);
                mf[a] = (float)m[a];
            }
            double norm = 0.0; /* float error is relative to the field, not to one component */
            for (a = 0; a < 3; ++a) norm += pow(strtod(cc[ccol[s][a]], NULL), 2);
            norm = sqrt(norm) > 1.0 ? sqrt(norm) : 1.0;
            for (a = 0; a < 3; ++a) {
                const double want = strtod(cc[ccol[s][a]], NULL);
                double got = tensorcal_Q[s][a] + tensorcal_Q_temp[s][a] * dT;
                float got_f = tensorcal_Q_f[s][a];
                double scale = fabs(want) > 1.0 ? fabs(want) : 1.0;
                for (k = 0; k < 3; ++k) {
                    got += (tensorcal_P[s][a][k] + tensorcal_P_temp[s][a][k] * dT) * m[k];
                    got_f += tensorcal_P_f[s][a][k] * mf[k];
                }
                if (fabs(got - want) / scale > worst) worst = fabs(got - want) / scale;
                if (!TENSORCAL_HAS_TEMPERATURE && fabs((double)got_f - want) / norm > worst_f)
                    worst_f = fabs((double)got_f - want) / norm;
                ++compared;
            }
        }
    }
    printf(
        "sensors %d identifiable %d temperature %d compared %ld max_rel_double %.3g max_rel_float "
        "%.3g\n",
        tensorcal_sensor_count, tensorcal_identifiable, TENSORCAL_HAS_TEMPERATURE, compared, worst,
        worst_f);
    return worst <= 1e-9 && worst_f <= 1e-6 && compared > 0 ? 0 : 1;
}
