#pragma once
// Keeping feet planted: foot contacts from the FeatureCodec, then two-bone IK on the legs.
//
// Legs: for each side the ankle is the FeatureCodec's heel/ankle foot joint (Foot_L / LeftFoot ...),
// the knee its parent and the hip (upper-leg joint) the knee's parent. Contacts: the codec's ankle
// contact flag (speed under kContactSpeed and height under kAnkleContactHeight above the clip's floor;
// a toe-only contact, as at push-off, does not plant the ankle).
//
// plant(): for each foot, each run of consecutive frames marked in `plant` is held at the ankle's world
// position (cm, all three coordinates) of the run's first frame; at each frame the leg is solved with
// solveTwoBoneIk (TwoBoneIk.h) and the ankle keeps its unplanted world orientation, so the toes follow.
// After the run the IK target eases back to the unplanted ankle over `easeFrames` frames (smoothstep), so
// the foot never jumps. Hips, spine and the root are untouched. Limits: a target out of the leg's reach
// straightens the leg and the ankle stops short; knees keep their bend plane (no pole control); no
// ground penetration check for the toes.
#include <array>
#include <vector>

#include "engine/features/FeatureCodec.h"
#include "engine/motion/Motion.h"

namespace momask::timeline {

using FootFlags = std::array<std::vector<bool>, 2>;   // [left, right][T]

class FootPlanter {
public:
    // momask::Error when the skeleton lacks the codec's foot/facing joints or an ankle has no knee and hip above it.
    explicit FootPlanter(const motion::Skeleton& skeleton);

    // Ankle contact flags of a motion on this skeleton (at least 2 frames).
    FootFlags contacts(const motion::Motion& motion) const;
    // Ankle contact flags read from feature rows' contact dims (> 0.5), de-normalised: the codec's own
    // measurement for encoded rows, the model's prediction for generated ones.
    static FootFlags contacts(const features::FeatureRows& rows);
    // Plants the marked runs (see above); returns the number of foot-frames solved (held + easing).
    int plant(motion::Motion& motion, const FootFlags& plant, int easeFrames = 4) const;
    // Ankle joint index of a side (0 = left, 1 = right).
    int ankle(int side) const { return legs_[side].ankle; }

private:
    struct Leg { int hip = -1, knee = -1, ankle = -1; };
    void solve(motion::Motion& motion, int frame, int side, const glm::vec3& target) const;

    features::FeatureCodec codec_;
    std::array<Leg, 2> legs_;
};

}  // namespace momask::timeline
