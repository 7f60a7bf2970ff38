/* scenario_sensors: the optional sensing sections of a scenario:
 *   rfid:   floor tags (a list and/or a pattern) and the robots' reader
 *   faults: encoder scale error and slip, paper 000's per-cycle disturbance,
 *           paper 003's turn error
 *   calibration: what the firmware believes of its geometry (make calibrate)
 *   grid:   the cell grid of paper 003 (7 x 7 cells of 170 mm by default)
 *   radio:  the robot-to-robot radio (the arena is the medium in simulation)
 * and the range sensors of robot_model (range_sensors: [...]).
 * All random faults draw from streams derived from the master seed. */
#ifndef SCENARIO_SENSORS_H
#define SCENARIO_SENSORS_H

#include "yamlcheck.h"

#define SCN_MAX_TAGS   256   /* what a scenario may hold; the firmware map may hold fewer */
#define SCN_MAX_RANGES 8

struct scenario;

typedef struct {
    int id;                  /* 1..65535, unique */
    double x_mm, y_mm;       /* tag centre, world frame */
} scn_tag_t;

typedef struct {
    int enabled;
    double radius_mm;              /* induction radius r of a read */
    double reader_offset_mm;       /* reader ahead of the axle centre, body x */
    double miss_probability;       /* a read that should fire does not */
    double false_read_probability; /* per robot and tick: a read of a random tag fires */
    int heading_fix;               /* firmware also corrects its heading from fixes (headfix.h) */
    int fix_at_entry;              /* a read puts the reader r before the tag centre, not on it */
    int n_tags;
    scn_tag_t tags[SCN_MAX_TAGS];
} scn_rfid_t;

typedef struct {
    double scale_left, scale_right;   /* encoder counts per true rotation, 1 = exact */
    double slip_std;                  /* per tick, relative counting error of each wheel (std) */
    int disturbance;                  /* paper 000's model: 1 = on */
    double disturbance_period_s;      /* one displacement per period (paper: the cycle T) */
    double disturbance_max_mm;        /* displacement magnitude U[0, max] in a random direction */
    double disturbance_max_deg;       /* heading error U[-max, max] */
    double turn_error_std_deg;        /* each turn in place gets an unseen heading error
                                         N(0, std) (paper 003, docs/algorithms.md); 0 = none */
} scn_faults_t;

/* The firmware's own geometry, as a calibration found it (tools/exp/calibrate.py,
 * UMBmark): absent = the nominal robot_model. The arena's physics always
 * uses robot_model. */
typedef struct {
    int enabled;
    double wheel_base_mm;             /* effective wheel base E_b * nominal [mm] */
    double wheel_diameter_ratio;      /* E_d = right / left wheel diameter */
} scn_calibration_t;

typedef struct {
    double angle_deg;        /* direction in the body frame, CCW from forward */
    double max_range_mm;     /* beyond it the reading is max_range_mm */
    double noise_std_mm;     /* Gaussian noise of a reading */
} scn_range_t;

typedef struct {
    int enabled;
    int cols, rows;          /* cells */
    double cell_mm;          /* cell side */
    double origin_x_mm, origin_y_mm;   /* lower-left corner of cell (0, 0) */
} scn_grid_t;

typedef struct {
    int enabled;
    double range_mm;          /* a receiver farther than this from the sender hears nothing */
    double loss_probability;  /* each delivery on each link is lost with this probability */
    double latency_ms;        /* a transmission of tick k arrives at the first tick at or after
                                 its send time + latency_ms (at least the next tick) */
    double period_ms;         /* each robot broadcasts its state this often */
} scn_radio_t;

/* Centre of grid cell (col, row) [mm]. */
void scenario_cell_centre(const scn_grid_t *g, int col, int row, double *x_mm, double *y_mm);

#endif
