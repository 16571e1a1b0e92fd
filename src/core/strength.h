/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Elastic-perfectly-plastic medium of Parshikov & Medin (2002): the
   contact solution for stress vectors (23)-(28), the deviatoric stress
   rate (A.4), the rotation rate (A.6), the rotation correction
   (B.14)-(B.15) and the Wilkins / von Mises return (A.9)-(A.10).

   Stress is sigma = -P I + S, tension positive (A.1).  The tangential
   breakup (25)-(28) acts alike on both in-plane axes S and T with the same
   impedance, so it is applied to the tangential vector part directly: no
   RST frame is built and the result cannot depend on its choice.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_STRENGTH_H
#define RIEMANN_SPH_CORE_STRENGTH_H

#include <cmath>

namespace RiemannSPH {

struct Vec3 {
  double x, y, z;
};

inline Vec3 operator+(const Vec3 &a, const Vec3 &b)
{
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(const Vec3 &a, const Vec3 &b)
{
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(double s, const Vec3 &a)
{
  return {s * a.x, s * a.y, s * a.z};
}
inline double dot(const Vec3 &a, const Vec3 &b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3 &a, const Vec3 &b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Symmetric tensor in LAMMPS's Voigt order xx, yy, zz, xy, xz, yz.
struct SymTensor {
  double xx, yy, zz, xy, xz, yz;
};

// From and to six doubles in the same order (LAMMPS per-atom arrays).
inline SymTensor from_voigt(const double *v)
{
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

inline void to_voigt(const SymTensor &s, double *v)
{
  v[0] = s.xx;
  v[1] = s.yy;
  v[2] = s.zz;
  v[3] = s.xy;
  v[4] = s.xz;
  v[5] = s.yz;
}

// v += scale * s
inline void add_voigt(double *v, double scale, const SymTensor &s)
{
  v[0] += scale * s.xx;
  v[1] += scale * s.yy;
  v[2] += scale * s.zz;
  v[3] += scale * s.xy;
  v[4] += scale * s.xz;
  v[5] += scale * s.yz;
}

inline Vec3 apply(const SymTensor &s, const Vec3 &e)
{
  return {s.xx * e.x + s.xy * e.y + s.xz * e.z, s.xy * e.x + s.yy * e.y + s.yz * e.z,
          s.xz * e.x + s.yz * e.y + s.zz * e.z};
}

// S : S
inline double double_dot(const SymTensor &s)
{
  return s.xx * s.xx + s.yy * s.yy + s.zz * s.zz + 2.0 * (s.xy * s.xy + s.xz * s.xz + s.yz * s.yz);
}

// Stress vector on the plane with normal e, sigma . e, of sigma = -P I + S (22), (B.8).
inline Vec3 stress_vector(double pressure, const SymTensor &deviator, const Vec3 &e)
{
  return apply(deviator, e) - pressure * e;
}

// One side of a contact in a solid: velocity, stress vector sigma^R on the
// contact plane, longitudinal and transverse impedances rho C^l, rho C^t.
struct SolidSide {
  Vec3 velocity;
  Vec3 traction;
  double impedance_l;
  double impedance_t;
};

struct SolidContact {
  Vec3 velocity;    // U*
  Vec3 traction;    // sigma*^R
};

// Acoustic breakup of (23)-(28) along e (from i to j).  Where the transverse
// impedances vanish (a fluid) no shear wave exists: the tangential traction
// is the pair mean of the (then zero) shear tractions and the tangential
// velocity the pair mean.
inline SolidContact solid_contact(const SolidSide &i, const SolidSide &j, const Vec3 &e)
{
  // normal parts, (23)-(24): sigma^RR plays the part of -P in (10)-(11)
  const double ui = dot(i.velocity, e), uj = dot(j.velocity, e);
  const double si = dot(i.traction, e), sj = dot(j.traction, e);
  double un, sn;
  const double zl = i.impedance_l + j.impedance_l;
  if (zl > 0.0) {
    un = (uj * j.impedance_l + ui * i.impedance_l + sj - si) / zl;
    sn = (sj * i.impedance_l + si * j.impedance_l + i.impedance_l * j.impedance_l * (uj - ui)) / zl;
  } else {
    un = 0.5 * (ui + uj);
    sn = 0.5 * (si + sj);
  }
  // tangential parts, (25)-(28), as vectors in the contact plane
  const Vec3 vi = i.velocity - ui * e, vj = j.velocity - uj * e;
  const Vec3 ti = i.traction - si * e, tj = j.traction - sj * e;
  Vec3 vt, tt;
  const double zt = i.impedance_t + j.impedance_t;
  if (zt > 0.0) {
    vt = (1.0 / zt) * (j.impedance_t * vj + i.impedance_t * vi + tj - ti);
    tt = (1.0 / zt) *
        (i.impedance_t * tj + j.impedance_t * ti + (i.impedance_t * j.impedance_t) * (vj - vi));
  } else {
    vt = 0.5 * (vi + vj);
    tt = 0.5 * (ti + tj);
  }
  return {vt + un * e, tt + sn * e};
}

// One pair's contribution to the deviatoric stress rate (A.4), divided by
// 2 G:  m_j W'/(rho_j h) [du (x) dr + dr (x) du - 2/3 I du.dr] / r  with
// du = U_i - U*, dr = r_j - r_i.
inline SymTensor deviatoric_strain_rate_term(double coefficient, const Vec3 &du, const Vec3 &dr,
                                             double r)
{
  const double c = coefficient / r;
  const double trace = 2.0 / 3.0 * dot(du, dr);
  return {c * (2.0 * du.x * dr.x - trace), c * (2.0 * du.y * dr.y - trace),
          c * (2.0 * du.z * dr.z - trace), c * (du.x * dr.y + du.y * dr.x),
          c * (du.x * dr.z + du.z * dr.x), c * (du.y * dr.z + du.z * dr.y)};
}

// One pair's contribution to the rotation rate (A.6): m_j W'/(rho_j h) (dr x du) / r.
inline Vec3 rotation_rate_term(double coefficient, const Vec3 &du, const Vec3 &dr, double r)
{
  return (coefficient / r) * cross(dr, du);
}

// Rotation correction (B.14)-(B.15).  (B.14) gives the direction cosines
// l[a'][a] of the body frame after a step dt of rotation rate w (first
// order); the deviator carried with the body is S_w = l^T S_e l, which is
// (A.8), S_w^{ab} = l^{a'a} l^{b'b} S_e^{a'b'}.  (B.15) prints l S l^T,
// which turns the stress against the body's rotation: we follow (A.8) (test
// RotateDeviator.FollowsTheBody, doc/theory.md).
inline SymTensor rotate_deviator(const SymTensor &s, const Vec3 &w, double dt)
{
  const double l[3][3] = {
      {1.0, w.z * dt, -w.y * dt}, {-w.z * dt, 1.0, w.x * dt}, {w.y * dt, -w.x * dt, 1.0}};
  const double m[3][3] = {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
  double ml[3][3], r[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      ml[a][b] = 0.0;
      for (int k = 0; k < 3; k++) ml[a][b] += m[a][k] * l[k][b];
    }
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      r[a][b] = 0.0;
      for (int k = 0; k < 3; k++) r[a][b] += l[k][a] * ml[k][b];
    }
  return {r[0][0],
          r[1][1],
          r[2][2],
          0.5 * (r[0][1] + r[1][0]),
          0.5 * (r[0][2] + r[2][0]),
          0.5 * (r[1][2] + r[2][1])};
}

// Wilkins correction (A.9)-(A.10): with f = 3 S:S, S is scaled by
// K_p = Y0 sqrt(2/f) when f > 2 Y0^2 (the von Mises yield surface
// sqrt(3/2 S:S) = Y0).
inline SymTensor von_mises_return(const SymTensor &s, double yield_stress)
{
  const double f = 3.0 * double_dot(s);
  if (f <= 2.0 * yield_stress * yield_stress) return s;
  const double k = yield_stress * std::sqrt(2.0 / f);
  return {k * s.xx, k * s.yy, k * s.zz, k * s.xy, k * s.xz, k * s.yz};
}

// Longitudinal and transverse wave speeds, C^l = sqrt((K + 4G/3)/rho), C^t = sqrt(G/rho);
// with a nonlinear EOS, K/rho is replaced by the square of its bulk sound speed.
inline double longitudinal_speed(double bulk_speed, double shear_modulus, double rho)
{
  return std::sqrt(bulk_speed * bulk_speed + 4.0 / 3.0 * shear_modulus / rho);
}

inline double transverse_speed(double shear_modulus, double rho)
{
  return std::sqrt(shear_modulus / rho);
}

// Plane stress (a thin plate in the xy plane, sigma^zz = 0, issue 3).  The
// 2D pair loop gives the deviatoric rate of plane strain, in which the zz
// entry is 2 G (0 - e/3) with e = eps_xx + eps_yy the in-plane dilatation
// rate.  The plate thins or thickens at the rate eps_zz that keeps sigma^zz
// constant, -K (e + eps_zz) + 2 G (eps_zz - (e + eps_zz)/3) = 0 with
// sigma^zz = -P + S^zz, i.e. eps_zz = -(K - 2G/3) / (K + 4G/3) e; its
// deviatoric part 2 G eps_zz (e_z (x) e_z - I/3) is added to the rate.
// K = rho c^2 of the EOS.  With P = S^zz (kept by the caller) sigma^zz
// stays 0 and the in-plane response is the plate's: sigma_xx rate =
// 4G (K + G/3) / (K + 4G/3) eps_xx under eps_yy = 0 (test PlaneStress.*).
inline SymTensor plane_stress_rate(const SymTensor &plane_strain_rate, double bulk_modulus,
                                   double shear_modulus)
{
  const double two_g = 2.0 * shear_modulus;
  if (!(two_g > 0.0)) return plane_strain_rate;
  const double dilatation = -3.0 * plane_strain_rate.zz / two_g;    // e
  const double eps_zz =
      -(bulk_modulus - two_g / 3.0) / (bulk_modulus + 2.0 * two_g / 3.0) * dilatation;
  SymTensor r = plane_strain_rate;
  r.xx -= two_g * eps_zz / 3.0;
  r.yy -= two_g * eps_zz / 3.0;
  r.zz += 2.0 * two_g * eps_zz / 3.0;
  return r;
}

// Longitudinal wave speed in a thin plate, sqrt(E / (rho (1 - nu^2))) =
// sqrt(4 G (K + G/3) / ((K + 4G/3) rho)), with K = rho c^2.
inline double plate_speed(double bulk_speed, double shear_modulus, double rho)
{
  const double k = rho * bulk_speed * bulk_speed;
  const double g = shear_modulus;
  return std::sqrt(4.0 * g * (k + g / 3.0) / ((k + 4.0 * g / 3.0) * rho));
}

}    // namespace RiemannSPH

#endif
