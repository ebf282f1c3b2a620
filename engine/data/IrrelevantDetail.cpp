#include "engine/data/IrrelevantDetail.h"

#include "engine/data/StableHash.h"

namespace momask::data {

namespace {

using Words = std::vector<const char*>;

const Words kWearers = {"The person", "They", "The figure", "This character", "The performer"};
const Words kColours = {"red", "dark blue", "black", "white", "grey", "green", "yellow", "faded", "bright orange",
                        "navy", "brown", "striped", "checked", "pale pink", "olive"};
const Words kTops = {"hoodie", "denim jacket", "leather jacket", "raincoat", "sweater", "t-shirt", "blazer", "tracksuit top",
                     "winter coat", "flannel shirt", "cardigan", "vest", "uniform", "long dress", "work shirt"};
const Words kBottoms = {"jeans", "shorts", "cargo trousers", "a knee-length skirt", "sweatpants", "dark slacks",
                        "running tights", "overalls"};
const Words kShoes = {"white sneakers", "heavy boots", "sandals", "polished shoes", "running shoes", "rain boots", "slippers"};
const Words kAccessories = {"a baseball cap", "a wool scarf", "round glasses", "a backpack", "a wide-brimmed hat",
                            "headphones around the neck", "a wristwatch", "a shoulder bag", "a beanie"};
const Words kHair = {"short dark hair", "long curly hair", "a grey ponytail", "a shaved head", "braided hair",
                     "messy blond hair", "a neat beard"};
const Words kPlaces = {"an empty parking garage", "a quiet park", "a sunlit studio", "a narrow hallway", "a busy train station",
                       "a school gym", "a rooftop at dusk", "an office lobby", "a muddy field", "a city sidewalk",
                       "a warehouse", "a museum gallery", "a living room", "a beach boardwalk", "a stage"};
const Words kLights = {"dim", "warm", "harsh", "soft", "flickering", "cold blue", "golden evening"};
const Words kWeather = {"It is raining lightly.", "Snow covers the ground.", "The afternoon is hot and still.",
                        "A light breeze is blowing.", "The sky is overcast.", "It is a clear, cold morning."};

const char* pick(const Words& words, SplitMix64& random) {
    return words[static_cast<size_t>(random.next() % words.size())];
}

}  // namespace

std::string irrelevantDetail(uint64_t seed) {
    SplitMix64 random(mix64(seed ^ 0x1D3A7E5Bull));
    const std::string who = pick(kWearers, random);
    const std::string wears = who == "They" ? " wear " : " wears ";
    switch (random.next() % 7) {
        case 0: return who + wears + "a " + pick(kColours, random) + " " + pick(kTops, random) + " and " + pick(kShoes, random) + ".";
        case 1: return who + wears + pick(kBottoms, random) + ", " + pick(kShoes, random) + " and " + pick(kAccessories, random) + ".";
        case 2: return who + (who == "They" ? " have " : " has ") + pick(kHair, random) + " and " + (who == "They" ? "wear " : "wears ") +
                       pick(kAccessories, random) + ".";
        case 3: return std::string("The scene takes place in ") + pick(kPlaces, random) + ".";
        case 4: return std::string("The lighting in ") + pick(kPlaces, random) + " is " + pick(kLights, random) + ".";
        case 5: return pick(kWeather, random);
        default:
            return std::string("A ") + pick(kColours, random) + " " + pick(kTops, random) + " hangs loosely on the " +
                   (random.next() % 2 ? "shoulders." : "frame.");
    }
}

std::string withDetail(const std::string& caption, const std::string& detail, uint64_t seed) {
    std::vector<size_t> ends;   // positions just after ". "
    for (size_t i = 0; i + 1 < caption.size(); ++i)
        if (caption[i] == '.' && caption[i + 1] == ' ') ends.push_back(i + 2);
    const bool endsSentence = !caption.empty() && caption.back() == '.';
    if (!endsSentence) return caption.empty() ? detail : caption + ". " + detail;
    const size_t slots = ends.size() + 2;   // before the first, between, after the last
    const size_t at = static_cast<size_t>(mix64(seed ^ 0x5E7711ull) % slots);
    if (at == 0) return detail + " " + caption;
    if (at == slots - 1) return caption + " " + detail;
    const size_t pos = ends[at - 1];
    return caption.substr(0, pos) + detail + " " + caption.substr(pos);
}

}  // namespace momask::data
