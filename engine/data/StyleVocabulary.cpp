#include "engine/data/StyleVocabulary.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace momask::data {

namespace {

std::map<std::string, StyleWords> table() {
    std::map<std::string, StyleWords> t;
    t["normal"] = {{{"a person", "the person"}, {"someone", "the person"}, {"an adult", "the adult"},
                    {"a figure", "the figure"}},
                   {"casually", "naturally", "calmly"},
                   {"in a relaxed, ordinary way", "with a natural, easy bearing", "in a plain, neutral style"},
                   {},
                   {"with ordinary, even steps"},
                   {"at an unhurried pace"}};
    t["happy"] = {{{"a cheerful person", "the cheerful person"}, {"a happy person", "the happy person"},
                   {"a joyful figure", "the joyful figure"}},
                  {"cheerfully", "happily", "joyfully"},
                  {"in high spirits", "with a light, bouncy air", "radiating good cheer"},
                  {},
                  {"with light, bouncy steps"},
                  {}};
    t["sad"] = {{{"a sad person", "the sad person"}, {"a sorrowful figure", "the sorrowful figure"},
                 {"a downcast person", "the downcast person"}},
                {"sadly", "gloomily", "dejectedly"},
                {"with a heavy heart", "as if weighed down by grief", "with a dejected air"},
                {"with drooping shoulders", "slumped forward in sorrow"},
                {"with heavy, reluctant steps"},
                {"slowly", "listlessly"}};
    t["angry"] = {{{"an angry person", "the angry person"}, {"a furious figure", "the furious figure"},
                   {"an irritated person", "the irritated person"}},
                  {"angrily", "furiously", "aggressively"},
                  {"full of barely contained rage", "with tense, forceful movements", "as if ready to explode"},
                  {"leaning forward aggressively"},
                  {"with hard, stomping steps"},
                  {}};
    t["proud"] = {{{"a proud person", "the proud person"}, {"a self-assured figure", "the self-assured figure"}},
                  {"proudly", "confidently", "haughtily"},
                  {"with a dignified bearing", "radiating pride", "as if showing off"},
                  {},
                  {"with measured, stately steps"},
                  {"at a stately pace"}};
    t["not-confident"] = {{{"a timid person", "the timid person"}, {"a hesitant person", "the hesitant person"},
                           {"a shy, insecure figure", "the shy figure"}},
                          {"timidly", "hesitantly", "nervously"},
                          {"as if unsure of themselves", "with a self-conscious air", "lacking confidence"},
                          {"with hunched, shrinking shoulders", "hunched as if trying to look small"},
                          {"with small, uncertain steps"},
                          {"cautiously"}};
    t["masculine"] = {{{"a masculine person", "the person"}, {"a burly, macho figure", "the macho figure"},
                       {"a tough-looking person", "the tough-looking person"}},
                      {"boldly", "firmly", "assertively"},
                      {"with a broad, masculine swagger", "in a strong, masculine way", "with a powerful, manly bearing"},
                      {},
                      {"with wide, heavy strides"},
                      {}};
    t["feminine"] = {{{"a graceful person", "the graceful person"}, {"an elegant, feminine figure", "the elegant figure"},
                      {"a feminine person", "the person"}},
                     {"gracefully", "elegantly", "daintily"},
                     {"with graceful, feminine poise", "in a soft, elegant manner", "with delicate, flowing movements"},
                     {},
                     {"with light, dainty steps"},
                     {}};
    t["childish"] = {{{"a childlike person", "the childlike person"}, {"a playful, childish figure", "the playful figure"}},
                     {"playfully", "childishly", "excitedly"},
                     {"like an excited child", "with childlike energy", "in a carefree, childish way"},
                     {},
                     {"with bouncy, skipping steps"},
                     {}};
    t["elderly"] = {{{"an elderly person", "the elderly person"}, {"an old person", "the old person"},
                     {"a frail, elderly figure", "the elderly figure"}, {"a senior citizen", "the senior"}},
                    {"carefully", "cautiously", "stiffly"},
                    {"with the stiffness of old age", "as an old person would", "with careful, frail movements"},
                    {"slightly hunched", "with a stooped back", "bent forward with age"},
                    {"with short, careful steps"},
                    {"slowly", "at a slow, careful pace"}};
    t["exhausted"] = {{{"a tired person", "the tired person"}, {"a weary figure", "the weary figure"},
                       {"an exhausted person", "the exhausted person"}, {"a worn-out person", "the worn-out person"}},
                      {"wearily", "sluggishly", "listlessly"},
                      {"as if utterly drained of energy", "with a weary air", "looking completely worn out"},
                      {"with slumped shoulders", "hunched over with fatigue"},
                      {"with heavy, dragging steps"},
                      {"slowly", "at a sluggish pace"}};
    t["active"] = {{{"an energetic person", "the energetic person"}, {"a lively figure", "the lively figure"},
                    {"an active person", "the active person"}},
                   {"energetically", "vigorously", "briskly"},
                   {"full of energy", "with lively, energetic movements", "with plenty of vigor"},
                   {},
                   {"with brisk, springy steps"},
                   {}};
    t["musical"] = {{{"a theatrical performer", "the performer"}, {"a person in a musical", "the performer"},
                     {"a showy stage performer", "the performer"}},
                    {"rhythmically", "theatrically", "flamboyantly"},
                    {"as if moving to music", "as if performing in a stage musical", "with a theatrical flourish"},
                    {},
                    {"with rhythmic, dance-like steps"},
                    {}};
    t["giant"] = {{{"a giant", "the giant"}, {"a hulking giant", "the giant"}, {"a huge, giant-like figure", "the huge figure"}},
                  {"ponderously", "heavily"},
                  {"as if enormous and heavy", "with the weight of a giant", "like a towering, massive creature"},
                  {"leaning forward under its own bulk"},
                  {"with heavy, lumbering steps", "with ground-shaking, lumbering strides"},
                  {"at a slow, ponderous pace"}};
    t["chimpira"] = {{{"a swaggering thug", "the thug"}, {"a street punk", "the punk"}, {"a cocky delinquent", "the delinquent"}},
                     {"menacingly", "cockily", "insolently"},
                     {"with a menacing, delinquent swagger", "with a tough-guy attitude", "like a small-time gangster looking for trouble"},
                     {"hunched with a threatening slouch"},
                     {"with a loose, swaggering gait"},
                     {}};
    t["youthful"] = {{{"a young person", "the young person"}, {"a youthful figure", "the youthful figure"},
                      {"a spry young person", "the young person"}},
                     {"lightly", "nimbly", "spryly"},
                     {"with youthful energy", "full of youthful vitality", "with a fresh, lively bearing"},
                     {},
                     {"with a light, springy step"},
                     {}};
    return t;
}

}  // namespace

StyleWords styleWords(const std::string& style) {
    static const std::map<std::string, StyleWords> words = table();
    std::string key = style;
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (key.empty()) key = "normal";
    if (key == "old") key = "elderly";
    if (key == "tired") key = "exhausted";
    if (key == "masculinity") key = "masculine";
    const auto found = words.find(key);
    if (found != words.end()) return found->second;
    StyleWords unknown = words.at("normal");
    unknown.manners = {"in a " + style + " manner", "with a " + style + " quality"};
    unknown.adverbs.clear();
    return unknown;
}

}  // namespace momask::data
