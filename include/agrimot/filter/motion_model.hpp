#pragma once
/// \file
/// What a motion model must provide, written down once and checked with static_asserts that read
/// as sentences, so that a model missing a member fails with that sentence instead of a page of
/// template errors.
///
/// A motion model is a policy type (like ConstantPosition and ConstantVelocity) with
/// - `ScalarType`, a floating-point type, and `int` constants `state_dim` and `measurement_dim`;
/// - `StateMatrix` (state_dim × state_dim) and `MeasurementMatrix` (measurement_dim × state_dim),
///   Eigen matrix types of ScalarType;
/// - `F(dt)` and `Q(dt)`, const members returning the transition and the process noise over dt
///   seconds (as StateMatrix), and `H()`, the measurement matrix (as MeasurementMatrix);
/// - `initial_state(z)`, the Gaussian state a first measurement z starts.
/// predict() and update() (filter/kalman.hpp) need these. The tracker needs in addition a 3D
/// measurement, the position, in the first three state components (state_dim ≥ 3, measurement_dim
/// = 3), a default constructor and copies; and, for the Tracker(config) constructor alone,
/// `set_process_noise(ScalarType)`, through which TrackerConfig::process_noise reaches the model.
/// A model may also declare `static constexpr bool identity_measurement = true` when H = I, which
/// lets update() leave the products with H out.

#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "agrimot/core/gaussian.hpp"

namespace agrimot {
namespace detail {

template <class M, class = void>
struct HasScalarType : std::false_type {};
template <class M>
struct HasScalarType<M, std::void_t<typename M::ScalarType>>
    : std::is_floating_point<typename M::ScalarType> {};

template <class M, class = void>
struct HasDimensions : std::false_type {};
template <class M>
struct HasDimensions<M, std::void_t<decltype(M::state_dim), decltype(M::measurement_dim)>>
    : std::bool_constant<(M::state_dim > 0 && M::measurement_dim > 0)> {};

template <class M, class = void>
struct HasMatrixTypes : std::false_type {};
template <class M>
struct HasMatrixTypes<
    M, std::void_t<typename M::ScalarType, decltype(M::state_dim), decltype(M::measurement_dim),
                   typename M::StateMatrix, typename M::MeasurementMatrix>>
    : std::bool_constant<
          std::is_same_v<typename M::StateMatrix,
                         Eigen::Matrix<typename M::ScalarType, M::state_dim, M::state_dim>> &&
          std::is_same_v<typename M::MeasurementMatrix,
                         Eigen::Matrix<typename M::ScalarType, M::measurement_dim, M::state_dim>>> {
};

template <class M, class = void>
struct HasTransition : std::false_type {};
template <class M>
struct HasTransition<
    M, std::void_t<typename M::StateMatrix,
                   decltype(std::declval<const M&>().F(std::declval<typename M::ScalarType>()))>>
    : std::is_convertible<decltype(std::declval<const M&>().F(
                              std::declval<typename M::ScalarType>())),
                          typename M::StateMatrix> {};

template <class M, class = void>
struct HasProcessNoise : std::false_type {};
template <class M>
struct HasProcessNoise<
    M, std::void_t<typename M::StateMatrix,
                   decltype(std::declval<const M&>().Q(std::declval<typename M::ScalarType>()))>>
    : std::is_convertible<decltype(std::declval<const M&>().Q(
                              std::declval<typename M::ScalarType>())),
                          typename M::StateMatrix> {};

template <class M, class = void>
struct HasMeasurement : std::false_type {};
template <class M>
struct HasMeasurement<
    M, std::void_t<typename M::MeasurementMatrix, decltype(std::declval<const M&>().H())>>
    : std::is_convertible<decltype(std::declval<const M&>().H()), typename M::MeasurementMatrix> {};

template <class M, class = void>
struct HasInitialState : std::false_type {};
template <class M>
struct HasInitialState<
    M,
    std::void_t<decltype(M::state_dim),
                decltype(std::declval<const M&>().initial_state(
                    std::declval<const Gaussian<typename M::ScalarType, M::measurement_dim>&>()))>>
    : std::is_convertible<
          decltype(std::declval<const M&>().initial_state(
              std::declval<const Gaussian<typename M::ScalarType, M::measurement_dim>&>())),
          Gaussian<typename M::ScalarType, M::state_dim>> {};

template <class M, class = void>
struct HasSetProcessNoise : std::false_type {};
template <class M>
struct HasSetProcessNoise<M, std::void_t<decltype(std::declval<M&>().set_process_noise(
                                 std::declval<typename M::ScalarType>()))>> : std::true_type {};

/// Whether M has the types and constants that the member checks below are stated in.
template <class M>
constexpr bool has_model_types_v =
    HasScalarType<M>::value&& HasDimensions<M>::value&& HasMatrixTypes<M>::value;

template <class M, bool = has_model_types_v<M>>
struct HasPositionMeasurement : std::false_type {};
template <class M>
struct HasPositionMeasurement<M, true>
    : std::bool_constant<(M::measurement_dim == 3 && M::state_dim >= 3)> {};

}  // namespace detail

/// Whether Model meets every requirement of the file comment that predict() and update() need.
template <class Model>
constexpr bool is_motion_model_v = detail::has_model_types_v<Model>&&
    detail::HasTransition<Model>::value&& detail::HasProcessNoise<Model>::value&&
        detail::HasMeasurement<Model>::value&& detail::HasInitialState<Model>::value;

/// Whether Tracker<Model> can be built: a motion model of a 3D position, default constructible
/// and copyable.
template <class Model>
constexpr bool is_tracker_model_v = is_motion_model_v<Model>&&
    detail::HasPositionMeasurement<Model>::value&& std::is_default_constructible_v<Model>&&
        std::is_copy_constructible_v<Model>&& std::is_copy_assignable_v<Model>;

/// Whether TrackerConfig::process_noise can reach Model, through Model::set_process_noise.
template <class Model>
constexpr bool has_set_process_noise_v =
    detail::HasScalarType<Model>::value&& detail::HasSetProcessNoise<Model>::value;

namespace detail {

/// One static_assert per requirement of a tracker's motion model, each a sentence; instantiating
/// this type is the check. The checks of the members are stated in the model's own types, so they
/// are made only once those exist: a model fails with the sentences that apply to it, not with
/// every consequence of a missing type.
template <class Model>
struct TrackerModelRequirements {
  static_assert(HasScalarType<Model>::value,
                "A motion model needs `using ScalarType = <float or double>;`.");
  static_assert(!HasScalarType<Model>::value || HasDimensions<Model>::value,
                "A motion model needs `static constexpr int state_dim` and `measurement_dim`, "
                "both positive.");
  static_assert(!(HasScalarType<Model>::value && HasDimensions<Model>::value) ||
                    HasMatrixTypes<Model>::value,
                "A motion model needs `StateMatrix` = Eigen::Matrix<ScalarType, state_dim, "
                "state_dim> and `MeasurementMatrix` = Eigen::Matrix<ScalarType, measurement_dim, "
                "state_dim>.");
  static constexpr bool types = has_model_types_v<Model>;
  static_assert(!types || HasTransition<Model>::value,
                "A motion model needs `StateMatrix F(ScalarType dt) const`, the state transition "
                "over dt seconds.");
  static_assert(!types || HasProcessNoise<Model>::value,
                "A motion model needs `StateMatrix Q(ScalarType dt) const`, the process noise "
                "gathered over dt seconds.");
  static_assert(!types || HasMeasurement<Model>::value,
                "A motion model needs `MeasurementMatrix H() const`, the measurement matrix.");
  static_assert(!types || HasInitialState<Model>::value,
                "A motion model needs `Gaussian<ScalarType, state_dim> initial_state(const "
                "Gaussian<ScalarType, measurement_dim>& z) const`, the state a first detection "
                "starts.");
  static_assert(!types || HasPositionMeasurement<Model>::value,
                "The tracker measures a 3D position: its motion model needs measurement_dim == 3 "
                "and the position in the first three of state_dim >= 3 state components.");
  static_assert(std::is_default_constructible_v<Model> && std::is_copy_constructible_v<Model> &&
                    std::is_copy_assignable_v<Model>,
                "The tracker's motion model must be default constructible and copyable.");
  /// Always true: what fails is one of the assertions above.
  static constexpr bool checked = true;
};

/// Model itself when it meets every requirement; otherwise a model that does, so that a tracker
/// of a bad model stops at the sentences of check_tracker_model() instead of failing again in
/// every member that uses the model.
template <class Model, class Fallback>
using TrackerModelOr = std::conditional_t<is_tracker_model_v<Model>, Model, Fallback>;

}  // namespace detail
}  // namespace agrimot
