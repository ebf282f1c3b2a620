#include "engine/lexicon/WordNet.h"

#include <algorithm>
#include <cctype>
#include <mutex>
#include <set>
#include <utility>

#include <wn.h>

namespace momask::lexicon {

namespace {

std::mutex& libraryLock() {
    static std::mutex lock;
    return lock;
}

int code(PartOfSpeech pos) {
    switch (pos) {
    case PartOfSpeech::Noun: return NOUN;
    case PartOfSpeech::Verb: return VERB;
    case PartOfSpeech::Adjective: return ADJ;
    case PartOfSpeech::Adverb: return ADV;
    }
    return NOUN;
}

PartOfSpeech fromCode(int wnPos) {
    switch (wnPos) {
    case VERB: return PartOfSpeech::Verb;
    case ADJ:
    case SATELLITE: return PartOfSpeech::Adjective;
    case ADV: return PartOfSpeech::Adverb;
    default: return PartOfSpeech::Noun;
    }
}

// "back_away" -> "back away"; an adjective's syntactic marker ("fast(a)") dropped; lower case.
std::string lemmaOf(const char* synsetWord) {
    std::string out;
    for (const char* c = synsetWord; *c && *c != '('; ++c)
        out += *c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
    return out;
}

std::string indexForm(const std::string& lemma) {
    std::string out = lemma;
    std::replace(out.begin(), out.end(), ' ', '_');
    return out;
}

// The synset offsets of `lemma` in `pos`, most frequent sense first (empty when WordNet lacks it).
std::vector<long> senseOffsets(const std::string& lemma, int pos) {
    std::string key = indexForm(lemma);
    IndexPtr index = index_lookup(key.data(), pos);
    if (!index) return {};
    std::vector<long> offsets(index->offset, index->offset + index->off_cnt);
    free_index(index);
    return offsets;
}

bool followed(int pointer) {
    return pointer == HYPERPTR || pointer == SIMPTR || pointer == VERBGROUP || pointer == PERTPTR;
}

}  // namespace

const WordNet* WordNet::instance() {
    static const WordNet* opened = [] {
        std::lock_guard<std::mutex> hold(libraryLock());
        return wninit() == 0 ? new WordNet() : nullptr;
    }();
    return opened;
}

std::vector<std::string> WordNet::baseForms(const std::string& word, PartOfSpeech pos) const {
    std::lock_guard<std::mutex> hold(libraryLock());
    std::vector<std::string> forms;
    if (!senseOffsets(word, code(pos)).empty()) forms.push_back(word);
    std::string key = indexForm(word);
    for (char* base = morphstr(key.data(), code(pos)); base; base = morphstr(nullptr, code(pos))) {
        const std::string lemma = lemmaOf(base);
        if (std::find(forms.begin(), forms.end(), lemma) == forms.end()) forms.push_back(lemma);
    }
    return forms;
}

int WordNet::taggedCount(const std::string& lemma, PartOfSpeech pos) const {
    std::lock_guard<std::mutex> hold(libraryLock());
    std::string key = indexForm(lemma);
    IndexPtr index = index_lookup(key.data(), code(pos));
    if (!index) return 0;
    int count = 0;
    for (int sense = 1; sense <= index->off_cnt; ++sense) count += GetTagcnt(index, sense);
    free_index(index);
    return count;
}

std::vector<WordNet::Neighbour> WordNet::neighbours(const std::string& lemma, PartOfSpeech pos, int maxDistance) const {
    std::lock_guard<std::mutex> hold(libraryLock());
    const std::vector<long> senses = senseOffsets(lemma, code(pos));
    std::vector<Neighbour> out;
    std::set<std::pair<std::string, PartOfSpeech>> listed{{lemma, pos}};
    std::set<std::pair<int, long>> seen;   // synsets, at the distance they were first reached
    std::vector<std::pair<int, long>> ring;   // (pos, offset) of the synsets one step further
    for (int distance = 0; distance <= maxDistance; ++distance) {
        // Distance d: the synsets one relation away from distance d - 1, then sense d's own synset.
        if (distance < static_cast<int>(senses.size())) ring.push_back({code(pos), senses[distance]});
        std::vector<std::pair<int, long>> next;
        for (auto [synsetPos, offset] : ring) {
            if (synsetPos == SATELLITE) synsetPos = ADJ;
            if (!seen.insert({synsetPos, offset}).second) continue;
            SynsetPtr synset = read_synset(synsetPos, offset, const_cast<char*>(""));
            if (!synset) continue;
            for (int w = 0; w < synset->wcount; ++w) {
                Neighbour n{lemmaOf(synset->words[w]), fromCode(synsetPos), distance};
                if (listed.insert({n.lemma, n.pos}).second) out.push_back(std::move(n));
            }
            for (int p = 0; p < synset->ptrcount; ++p)
                if (followed(synset->ptrtyp[p])) next.push_back({synset->ppos[p], synset->ptroff[p]});
            free_synset(synset);
        }
        ring = std::move(next);
    }
    return out;
}

}  // namespace momask::lexicon
