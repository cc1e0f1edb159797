// What a linear model says about compatibility: its modes, each as a natural frequency and a
// damping ratio with the states that take part most (named by module instance and the
// report's symbols), the pairs of lightly damped modes of different modules close enough in
// frequency to interact, and the frequency response from each input to each output.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "engine/run/linearize.h"

namespace skidflow {

struct Participation {
  int state = 0;         // index into LinearModel::states
  double factor = 0.0;   // |v_k w_k| normalized so a mode's factors sum to 1
};

struct Mode {
  std::complex<double> eigenvalue;  // 1/s; one of each conjugate pair (imaginary part >= 0)
  double frequency_hz = 0.0;        // natural frequency |lambda| / (2 pi)
  double damping_ratio = 0.0;       // -Re(lambda) / |lambda|; 1 for a real mode that decays
  bool oscillatory = false;         // a complex pair
  std::vector<Participation> participation;  // largest first
  std::string module;               // the instance with the largest share of the participation
};

// The states nothing depends on: integrals of outputs such as the energy terms and the
// distance run, whose columns of A are zero (after removing the others of their kind). Each
// adds an eigenvalue 0 that belongs to no physical mode, and many of them make A defective,
// so they are left out of the modes. In the order of the state vector.
std::vector<int> AccumulatorStates(const LinearModel& lin);

// Every mode of A but those of the accumulators, sorted by natural frequency. Participation
// factors from the right and left eigenvectors (Perez-Arriaga, Verghese and Schweppe 1982):
// p_ki = |v_ki w_ik|, normalized so a mode's factors sum to 1.
std::vector<Mode> Modes(const LinearModel& lin);

// "line.QBL 0.48, brake.XP 0.31": the states whose factors reach `at_least`, at most `most`.
std::string DescribeParticipation(const LinearModel& lin, const Mode& mode, double at_least = 0.1, int most = 4);

// Pairs (i, j) of oscillatory modes of different modules whose natural frequencies are within
// `ratio` of each other and whose damping ratios are both below `damping`: the resonances that
// may couple (the report's §II.4.A concern: brake torque response in a line's 100-200 cps band).
std::vector<std::pair<int, int>> CloseModes(const std::vector<Mode>& modes, double ratio = 1.5, double damping = 0.1);

// G(j 2 pi f) = C (j 2 pi f I - A)^-1 B + D for one input and one output, in the signals'
// declared units (output unit per input unit).
std::complex<double> FrequencyResponse(const LinearModel& lin, int input, int output, double frequency_hz);

}  // namespace skidflow
