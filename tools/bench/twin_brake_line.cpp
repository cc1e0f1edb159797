#include "tools/bench/twin_brake_line.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skidflow::bench {

namespace {
constexpr double kG = 386.08858;
// diagrams/brake.json
constexpr double ABP = 13.3, WBB = 138.0 / kG, CBR = 5850, CB1 = 6.2e5, ETAB = 0.01;
const double DB1 = ETAB * CB1 / std::sqrt(CB1 / WBB);
constexpr double SB1 = 1.55 / ABP, CB2 = 0, SB2 = SB1, FBR0 = ABP * 100;
const double DB2 = ETAB * CB2 / std::sqrt(CB1 / WBB);
constexpr double CBB = CB1, SBB = 0;
const double DBB = ETAB * CBB / std::sqrt(CBB / WBB);
constexpr double HB1 = 0.05, HB2 = 1 - HB1, HOFC = 28.8, HOFP = 0.20, MUK = 0.15, MUKP = 0.10, GFM = 1.50;
constexpr double VFS = 17, VFR = VFS / 10, RBI = 4.40, RBT = 6.25, RBO = 8.25, RBP = RBT, NR = 7;
constexpr double MUB1 = 0.15, MUB2 = 0.10, KB = 0.03, VBR = 1;
// diagrams/hydraulics/line_option_c.json
constexpr double PR = 50, CD = 0.61, RHO = 0.0307 / kG, DPL = 0.2, B = 218000, EBL = 30e6, DBLT = 6.13;
constexpr double BBL = B / (1 + B * DBLT / EBL), ABL = 0.0395, SBL = 191;
constexpr double VBL = 2 * ABL * SBL / (std::numbers::pi * std::numbers::pi), K = 8.26;
constexpr double DTBL = K * RHO / (2 * ABL * ABL), RL = 1.5e-4, DRBL = RL * SBL / (ABL * ABL);
constexpr double AB0 = 2.0, ABPS = 6.65, VB0 = 4.00, BB = B;

double Sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }
double Orifice(double coefficient, double dp) { return coefficient * dp / std::pow(dp * dp + DPL * DPL, 0.25); }
}  // namespace

BrakeLineTwin::BrakeLineTwin(double supply_psi, double port_area_in2, double wheel_rad_s)
    : pmv_(supply_psi), acv1_(port_area_in2), wb_(wheel_rad_s) {}

void BrakeLineTwin::InitialState(double* x) const {
  x[0] = 0;              // XPD
  x[1] = -FBR0 / CBB;    // XP
  x[2] = 0;              // QBL
  x[3] = x[4] = x[5] = PR;  // PCV, PBL, PB
  x[6] = 0;              // VIN
}

void BrakeLineTwin::Derivative(double /*t*/, const double* x, double* xdot) {
  const double XPD = x[0], XP = x[1], QBL = x[2], PCV = x[3], PBL = x[4], PB = x[5];
  // Brake, eqs 1.1-1.12 as in diagrams/brake.json.
  const double FB1 = XP > SB1 ? CB1 * (XP - SB1) + DB1 * XPD : 0;
  const double FB2 = XP > SB2 ? CB2 * (XP - SB2) + DB2 * XPD : 0;
  const double FB = FB1 + FB2;
  const double VB = RBT * wb_;
  const double MUBS = (MUB2 + (MUB1 - MUB2) * std::exp(-KB * std::abs(VB))) * std::clamp(VB / VBR, -1.0, 1.0);
  const double TBT = 2 * RBT * NR * FB * MUBS;
  const double GF = std::abs(XPD) >= VFS ? Sign(XPD) : Sign(XPD) * std::min(GFM * std::abs(XPD) / VFR, GFM - (GFM - 1) * std::abs(XPD) / VFS);
  const double FKP = std::abs(TBT) * GF * MUK * (HB1 / RBI + 1 / RBO);
  const double FOR = GF * (HOFC + HOFP * PB + std::abs(TBT) * MUKP * HB2 / RBP);
  const double FBR = FBR0 + CBR * XP;
  const double FBB = XP <= SBB ? -CBB * (XP - SBB) - DBB * XPD : 0;
  const double FNET = PB * ABP - FB - FBR + FBB;
  const double FFR = FKP + FOR;
  // Line option c, eqs 2.12-2.24c as in diagrams/hydraulics/line_option_c.json.
  const double QCV1 = Orifice(CD * acv1_ * std::sqrt(2 / RHO), pmv_ - PCV);
  const double QCV2 = 0.0;  // the return port is shut
  const double QCV = QCV1 - QCV2;
  const double QB = Orifice(AB0, PBL - PB);
  const double VBRK = VB0 + ABPS * XP;
  xdot[0] = (FNET - FFR) / WBB;
  xdot[1] = XPD;
  xdot[2] = (ABL / (RHO * SBL)) * (PCV - PBL - DRBL * QBL - DTBL * QBL * std::abs(QBL));
  xdot[3] = (BBL / VBL) * (QCV - QBL);
  xdot[4] = (BBL / VBL) * (QBL - QB);
  xdot[5] = (BB / VBRK) * (QB - ABPS * XPD);
  xdot[6] = QCV;
}

}  // namespace skidflow::bench
