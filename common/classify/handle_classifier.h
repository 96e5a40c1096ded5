#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "classify/part_code.h"

namespace gbc {

/// One labelled two-part object of the training set (thesis 3.6.2): the codes of its parts
/// (code_parts over both, so sizes share the object's normalisation) and which one is grasped.
struct TwoPartExample {
  std::string category;        ///< archetype, e.g. "mug"
  int variant = 0;             ///< variant index within the archetype
  PartCode first = PartCode::Zero();   ///< code of part 0
  PartCode second = PartCode::Zero();  ///< code of part 1
  int grasped = 0;             ///< 0: `first` is grasped; 1: `second`
};

/// Training of the 16-5-1 perceptron (thesis 3.6.3): sigmoid units, back-propagation.
struct HandleClassifierOptions {
  int hidden_units = 5;          ///< hidden layer size (thesis: 5, "chosen empirically")
  double learning_rate = 0.05;   ///< back-propagation weight gradient scale (OpenCV bpDWScale)
  double momentum = 0.1;         ///< back-propagation momentum (OpenCV bpMomentScale)
  int max_epochs = 1500;         ///< passes over the training pairs at most
  double epsilon = 1e-7;         ///< stop when the error changes by less than this between epochs
  /// The order of the training rows (a Fisher-Yates shuffle by this seed), the cross-validation
  /// fold shuffle (cross_validate), and cv::theRNG() before training. OpenCV 4.6's ANN_MLP draws
  /// its initial weights and back-propagation order from a generator of its own with a fixed
  /// state, so the seed acts on the network through the row order alone; the same examples in
  /// the same order with the same seed give the same network.
  std::uint64_t seed = 1;
};

/// One comparison of the tournament: parts a and b met, `winner` went on.
struct TournamentMatch {
  int a = 0;             ///< the current winner (the earlier part)
  int b = 0;             ///< the challenger
  int winner = 0;        ///< a or b
  double margin = 0.0;   ///< |match_preference(a, b)|, about [0, 1] (outputs reach ~1.05): how clear it was
};

/// The classifier's answer for one object.
struct HandleChoice {
  int handle = -1;                     ///< index of the chosen part (the tournament's winner)
  std::vector<double> scores;          ///< per part: mean probability-like match preference over every other part, [0, 1] (1 part: 1)
  std::vector<TournamentMatch> matches;  ///< the tournament, in order (S - 1 of them)
  std::string model_version;           ///< HandleClassifier::version() of the model used
};

/// The handle classifier: a 16-5-1 multilayer perceptron (cv::ml::ANN_MLP, symmetric sigmoid,
/// back-propagation; thesis 3.6.3) that, given the codes of two parts of an object, says
/// whether the first is the one a person grasps, and a pairwise tournament over the parts of
/// multi-part objects. The network output f(a, b) is in about [-1, 1], > 0 for "a grasped";
/// decisions use the antisymmetrised f(a, b) - f(b, a) so that the order of a pair never
/// changes the answer. Value type (shares the immutable trained network).
class HandleClassifier {
 public:
  /// Trains on both orders of every example (2 x examples.size() rows): the same examples in the
  /// same order with the same options give the same network (see HandleClassifierOptions::seed).
  /// @throws std::invalid_argument on no examples, a non-finite code, grasped not 0/1, or
  ///         options out of range (hidden_units < 1, learning_rate <= 0, momentum < 0,
  ///         max_epochs < 1, epsilon < 0); the message names the value.
  static HandleClassifier train(const std::vector<TwoPartExample>& examples,
                                const HandleClassifierOptions& options = {});

  /// Reads a model written by save().
  /// @throws std::runtime_error if the file cannot be read, is not a gbc handle model, or has
  ///         another format version (the message names the path and what was found).
  static HandleClassifier load(const std::string& path);

  /// Writes the model (cv::FileStorage YAML or XML by the extension) with its format and
  /// version strings. @throws std::runtime_error if the file cannot be written.
  void save(const std::string& path) const;

  /// "handle-mlp/1 16-5-1 seed=S examples=N epochs=E": what trained it.
  const std::string& version() const;

  /// Raw network output for the ordered pair (first, second): about [-1, 1], > 0 when the
  /// first is grasped.
  double output(const Eigen::Ref<const PartCode>& first, const Eigen::Ref<const PartCode>& second) const;

  /// Antisymmetric preference (output(a, b) - output(b, a)) / 2, in about [-1, 1]: > 0 when a is
  /// the grasped one of the two.
  double preference(const Eigen::Ref<const PartCode>& a, const Eigen::Ref<const PartCode>& b) const;

  /// The preference of a tournament match between two parts of a multi-part object: the pair
  /// is judged as the two-part object the network learned from, so both parts' sizes (a1, a2,
  /// a3) are divided by the larger size of the two before preference() (thesis 3.6.3 considers
  /// the parts two by two). A match of two parts smaller than the object's largest (a knife's
  /// handle and bolster beside its blade) then reads as a handle and a bolster, not as two
  /// specks; when one of the two carries the object's largest size (always, for two parts)
  /// it is preference() itself.
  double match_preference(const Eigen::Ref<const PartCode>& a, const Eigen::Ref<const PartCode>& b) const;

  /// Which part of a two-part example is grasped (0 or 1), by preference().
  int predict(const TwoPartExample& example) const;

  /// The handle of an object of S >= 1 parts (thesis 3.6.3): part 0 meets part 1, the winner
  /// meets part 2, and so on, each match decided by match_preference(); plus the per-part score
  /// of every part (from the same match preferences).
  /// @param codes 8 x S part codes (code_parts).
  /// @throws std::invalid_argument if codes has not 8 rows or no column.
  HandleChoice choose(const Eigen::Ref<const Eigen::MatrixXd>& codes) const;

  struct Impl;

 private:
  explicit HandleClassifier(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// Accuracy over examples: the fraction whose grasped part predict() gets right.
double classification_accuracy(const HandleClassifier& classifier, const std::vector<TwoPartExample>& examples);

/// k-fold cross-validation (thesis 5.1.2).
struct CrossValidationResult {
  int folds = 0;
  std::vector<double> train_accuracy;  ///< per fold, on its training examples, [0, 1]
  std::vector<double> test_accuracy;   ///< per fold, on its held-out examples, [0, 1]
  double mean_train_accuracy = 0.0;
  double mean_test_accuracy = 0.0;
  std::vector<std::string> misclassified;  ///< "category/variant" of every test-fold error
};

/// Splits the examples into `folds` folds (a fixed-seed shuffle by options.seed; fold sizes
/// differ by at most one), trains on all folds but one and tests on that one, for each fold.
/// @throws std::invalid_argument if folds < 2 or there are fewer examples than folds.
CrossValidationResult cross_validate(const std::vector<TwoPartExample>& examples, int folds = 10,
                                     const HandleClassifierOptions& options = {});

}  // namespace gbc
