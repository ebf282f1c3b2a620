#ifndef MOMASK_SENTENCEPIECE_API_H
#define MOMASK_SENTENCEPIECE_API_H
/* The plain C API of the momask_spm module: the only code that links sentencepiece (Debian's
 * libsentencepiece carries its own protobuf, which clashes with libtorch's; see BUILD-NOTES trap 2).
 * engine/model/SentencePiece.h opens the module with dlopen and is the C++ face of this API.
 *
 * No C++ type or exception crosses it. Buffers are owned by the caller:
 * - functions that fill a buffer return the full length of the result (ids or bytes, no NUL),
 *   writing min(length, capacity) items; a caller whose buffer was too small calls again;
 * - a negative return (or NULL) is a failure, described in `error` (NUL-terminated, cut to
 *   `error_capacity` bytes).
 * Text is UTF-8 with an explicit byte length. Ids are sentencepiece piece ids. */
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#pragma GCC visibility push(default) /* the module is built with hidden visibility; this is its only export */

#define MOMASK_SPM_API_VERSION 1

typedef struct MomaskSpm MomaskSpm;

/* MOMASK_SPM_API_VERSION of the module; the loader refuses a module with another version. */
int32_t momask_spm_api_version(void);

/* Loads a sentencepiece .model file; NULL on failure. Free with momask_spm_free. */
MomaskSpm* momask_spm_load(const char* model_path, char* error, size_t error_capacity);
void momask_spm_free(MomaskSpm* spm);

/* Text -> piece ids (no BOS/EOS added). */
int64_t momask_spm_encode(const MomaskSpm* spm, const char* text, size_t text_length, int32_t* ids,
                          size_t capacity, char* error, size_t error_capacity);
/* Piece ids -> text (control ids such as PAD and EOS decode to nothing; an id out of range fails). */
int64_t momask_spm_decode(const MomaskSpm* spm, const int32_t* ids, size_t count, char* text,
                          size_t capacity, char* error, size_t error_capacity);

int32_t momask_spm_vocab_size(const MomaskSpm* spm);
/* The id of a piece, or the UNK id for a piece not in the vocabulary. */
int32_t momask_spm_piece_to_id(const MomaskSpm* spm, const char* piece, size_t piece_length);
/* The piece of an id (bytes), or -1 for an id out of range. */
int64_t momask_spm_id_to_piece(const MomaskSpm* spm, int32_t id, char* piece, size_t capacity);
/* Reserved ids, -1 where the model defines none. */
int32_t momask_spm_pad_id(const MomaskSpm* spm);
int32_t momask_spm_eos_id(const MomaskSpm* spm);
int32_t momask_spm_unk_id(const MomaskSpm* spm);
int32_t momask_spm_bos_id(const MomaskSpm* spm);

/* Trains a unigram model on `count` sentences (sentences[i] has lengths[i] bytes) and writes it
 * to `model_path` (atomically). Reserved ids follow T5: PAD 0, EOS 1, UNK 2, no BOS.
 * `vocab_size` is an upper bound: a small corpus may give fewer pieces. 0 on success, -1 on failure. */
int32_t momask_spm_train(const char* const* sentences, const size_t* lengths, size_t count, int32_t vocab_size,
                         const char* model_path, char* error, size_t error_capacity);

#pragma GCC visibility pop
#ifdef __cplusplus
}
#endif

#endif
