// The RDQ18-ANN active force model of Regazzoni, Dede', Quarteroni (CMAME
// 2020): a two-state neural-network ODE surrogate of the RDQ18 sarcomere
// model, with its published weights read from CSV files (GitHub
// FrancescoRegazzoni/cardiac-activation-ann; paper Sec. 2.2.2;
// docs/activation.md).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace solver::activation
{
  /**
   * The RDQ18-ANN network (Regazzoni, Dede', Quarteroni, "Machine learning of
   * multiscale active force generation models for the efficient simulation
   * of cardiac electromechanics", CMAME 365 (2020) 113268, Sec. 4 and
   * Appendix A; used by Piersanti et al., CMAME 391 (2022) 114607,
   * Sec. 2.2.2). With the state \f$\mathbf s = (s_1, s_2)\f$, the
   * intracellular calcium \f$Ca\f$ [uM] and the sarcomere length \f$SL\f$
   * [um], and time in seconds,
   * \f[
   *   \dot{\mathbf s} = \mathbf f(\mathbf s, Ca, SL)
   *   = W_2 \tanh\big(W_1 \tanh(W_0 [Ca; SL; s_1; s_2] - \mathbf b_0)
   *       - \mathbf b_1\big) - \mathbf b_2,
   *   \qquad P = G(\mathbf s) = s_1,
   * \f]
   * with \f$W_0 \in \mathbb R^{6\times4}\f$, \f$W_1 \in \mathbb
   * R^{6\times6}\f$, \f$W_2 \in \mathbb R^{2\times6}\f$; the biases are
   * subtracted. \f$P\f$ is the permissivity, the fraction of contractile
   * units in the force-generating state.
   *
   * The weights are the authors' (GitHub FrancescoRegazzoni/
   * cardiac-activation-ann, MIT licence), shipped in
   * assets/activation/rdq18_ann/ (layout in its README.md).
   */
  class Rdq18Ann
  {
  public:
    /// Number of state variables.
    static constexpr std::size_t n_states = 2;
    /// Number of network inputs: Ca, SL, s_1, s_2.
    static constexpr std::size_t n_inputs = 4;
    /// Neurons in each of the two hidden layers.
    static constexpr std::size_t n_hidden = 6;

    using State = std::array<double, n_states>;

    /**
     * Reads weights_{0,1,2}.csv, biases_{0,1,2}.csv and initial_state.csv
     * from @p folder. Weight files hold one row per output neuron; a bias
     * or state file holds its n values either on one row or one per line.
     *
     * @throws core::InputError naming the file, the line and the entry
     * ("weights_1.csv row 3 column 2") for a missing file, a wrong number
     * of rows or columns, or an entry that is not a finite number.
     */
    static Rdq18Ann
    load(const std::string &folder);

    /**
     * The right-hand side \f$\mathbf f(\mathbf s, Ca, SL)\f$ above.
     *
     * @param[in] s the state \f$(s_1, s_2)\f$ [-]
     * @param[in] calcium \f$Ca\f$, intracellular calcium [uM]
     * @param[in] sarcomere_length \f$SL\f$ [um]
     * @param[out] ds_dt \f$\dot{\mathbf s}\f$ [1/s]
     */
    void
    rhs(const State &s,
        const double calcium,
        const double sarcomere_length,
        State       &ds_dt) const
    {
      ds_dt = evaluate(s, calcium, sarcomere_length);
    }

    /**
     * The same right-hand side for any number type (automatic
     * differentiation, SIMD): the one place the network is written.
     *
     * @tparam Tag distinguishes an instantiation compiled with other flags
     * (the vectorized loop of ActiveForceModel::advance()) from the
     * default one, so that the linker never mixes the two.
     */
    template <typename Number, typename Tag = void>
    std::array<Number, n_states>
    evaluate(const std::array<Number, n_states> &s,
             const Number                        calcium,
             const Number                        sarcomere_length) const;

    /**
     * The authors' initial state (initial_state.csv): the equilibrium at
     * \f$Ca = 0.1\f$ uM and \f$SL = 2.2\f$ um.
     */
    State
    initial_state() const
    {
      return initial_state_;
    }

    /// \f$P = G(\mathbf s) = s_1\f$ (CMAME 2020, Sec. 4) [-].
    static double
    permissivity(const State &s)
    {
      return s[0];
    }

  private:
    Rdq18Ann() = default;

    std::array<std::array<double, n_inputs>, n_hidden> weights_0_{};
    std::array<std::array<double, n_hidden>, n_hidden> weights_1_{};
    std::array<std::array<double, n_hidden>, n_states> weights_2_{};
    std::array<double, n_hidden>                       biases_0_{};
    std::array<double, n_hidden>                       biases_1_{};
    std::array<double, n_states>                       biases_2_{};
    State                                              initial_state_{};
  };

  template <typename Number, typename Tag>
  inline std::array<Number, Rdq18Ann::n_states>
  Rdq18Ann::evaluate(const std::array<Number, n_states> &s,
                     const Number                        calcium,
                     const Number                        sarcomere_length) const
  {
    using std::tanh;
    const std::array<Number, n_inputs> input{
      {calcium, sarcomere_length, s[0], s[1]}};

    std::array<Number, n_hidden> layer_0;
#pragma GCC unroll 6
    for (std::size_t i = 0; i < n_hidden; ++i)
      {
        Number sum = -biases_0_[i];
#pragma GCC unroll 4
        for (std::size_t j = 0; j < n_inputs; ++j)
          sum += weights_0_[i][j] * input[j];
        layer_0[i] = tanh(sum);
      }

    std::array<Number, n_hidden> layer_1;
#pragma GCC unroll 6
    for (std::size_t i = 0; i < n_hidden; ++i)
      {
        Number sum = -biases_1_[i];
#pragma GCC unroll 6
        for (std::size_t j = 0; j < n_hidden; ++j)
          sum += weights_1_[i][j] * layer_0[j];
        layer_1[i] = tanh(sum);
      }

    std::array<Number, n_states> ds_dt;
#pragma GCC unroll 2
    for (std::size_t i = 0; i < n_states; ++i)
      {
        Number sum = -biases_2_[i];
#pragma GCC unroll 6
        for (std::size_t j = 0; j < n_hidden; ++j)
          sum += weights_2_[i][j] * layer_1[j];
        ds_dt[i] = sum;
      }
    return ds_dt;
  }
} // namespace solver::activation
