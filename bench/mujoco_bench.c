// Side-by-side reference for crates/sim: MuJoCo's C mj_step on the same iiwa7 URDF, 1 ms,
// free arm (no limits, no contacts, the plant's armature), Euler and RK4. Prints the time per
// step and the energy drift over 80 s. Built and run by bench/mujoco_bench.sh.
#include <math.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <time.h>

static const double ARM[7] = {7.171875e-5, 1.737109e-4, 1.266406e-4, 7.09765e-5, 5.4375e-5, 5.4765e-5, 5.4375e-5};
static const double Q0[7] = {-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8};
static const double QD0[7] = {0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8};

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void reset(const mjModel* m, mjData* d) {
  mj_resetData(m, d);
  for (int i = 0; i < 7; i++) {
    d->qpos[i] = Q0[i] * M_PI / 180.0;
    d->qvel[i] = QD0[i];
  }
  mj_forward(m, d);
}

int main(int argc, char** argv) {
  char err[1000];
  mjModel* m = mj_loadXML(argv[1], NULL, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  for (int i = 0; i < m->njnt; i++) m->jnt_limited[i] = 0;
  for (int i = 0; i < m->nv; i++) {
    m->dof_armature[i] = 0.03 * ARM[i] * 160.0 * 160.0;
    m->dof_damping[i] = 0;
  }
  m->opt.timestep = 0.001;
  m->opt.enableflags |= mjENBL_ENERGY;
  m->opt.disableflags |= mjDSBL_CONTACT;
  mjData* d = mj_makeData(m);
  const char* names[2] = {"Euler", "RK4"};
  int integrators[2] = {mjINT_EULER, mjINT_RK4};
  for (int k = 0; k < 2; k++) {
    m->opt.integrator = integrators[k];
    reset(m, d);
    double e0 = d->energy[0] + d->energy[1], worst = 0;
    double t0 = now();
    for (int s = 0; s < 80000; s++) {
      mj_step(m, d);
      double e = d->energy[0] + d->energy[1];
      if (fabs(e - e0) > worst) worst = fabs(e - e0);
    }
    double t1 = now();
    // timing alone, without the energy bookkeeping
    m->opt.enableflags &= ~mjENBL_ENERGY;
    double best = 1e9;
    for (int rep = 0; rep < 5; rep++) {
      reset(m, d);
      double a = now();
      for (int s = 0; s < 20000; s++) mj_step(m, d);
      double b = (now() - a) / 20000 * 1e9;
      if (b < best) best = b;
    }
    // A slow trial's 78 s of plant alone (no controller), best of 3.
    double trial = 1e9;
    for (int rep = 0; rep < 3; rep++) {
      reset(m, d);
      double a = now();
      for (int s = 0; s < 78000; s++) mj_step(m, d);
      if (now() - a < trial) trial = now() - a;
    }
    m->opt.enableflags |= mjENBL_ENERGY;
    printf("mj_step %-5s 1 ms: %7.0f ns/step (best of 5 x 20000), max |dE| over 80 s = %.3e J (%.2f s incl. energy); 78 s of plant: %.1f ms\n",
           names[k], best, worst, t1 - t0, trial * 1e3);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
