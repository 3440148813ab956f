"""A byte-level BPE tokenizer trained on our own corpus (manual digests, instructions, plans, questions).

Digits are split one per token, so that numbers (angles, counts, box corners) are spelled the same way
everywhere and the constrained decoder can allow digit by digit. The special tokens are the ones the
Qwen2.5-VL architecture expects for images, plus an answer marker.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable

from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers
from transformers import PreTrainedTokenizerFast

EOS = "<|endoftext|>"
ANSWER = "<|answer|>"
VISION_START = "<|vision_start|>"
VISION_END = "<|vision_end|>"
IMAGE_PAD = "<|image_pad|>"
VIDEO_PAD = "<|video_pad|>"
SPECIAL_TOKENS = (EOS, ANSWER, VISION_START, VISION_END, IMAGE_PAD, VIDEO_PAD)


def train_tokenizer(texts: Iterable[str], vocab_size: int = 4096) -> PreTrainedTokenizerFast:
    """Train the BPE on `texts` (deterministic for the same texts in the same order)."""
    bpe = Tokenizer(models.BPE(unk_token=None))
    bpe.pre_tokenizer = pre_tokenizers.Sequence([pre_tokenizers.Digits(individual_digits=True),
                                                 pre_tokenizers.ByteLevel(add_prefix_space=False)])
    bpe.decoder = decoders.ByteLevel()
    trainer = trainers.BpeTrainer(vocab_size=vocab_size, special_tokens=list(SPECIAL_TOKENS),
                                  initial_alphabet=pre_tokenizers.ByteLevel.alphabet(), show_progress=False)
    bpe.train_from_iterator(texts, trainer=trainer)
    return wrap(bpe)


def wrap(bpe: Tokenizer) -> PreTrainedTokenizerFast:
    """A transformers tokenizer around a `tokenizers` BPE, with our special tokens set."""
    tok = PreTrainedTokenizerFast(tokenizer_object=bpe, eos_token=EOS, pad_token=EOS,
                                  additional_special_tokens=[ANSWER, VISION_START, VISION_END, IMAGE_PAD, VIDEO_PAD])
    tok.model_max_length = 8192
    return tok


def load_tokenizer(path: Path | str) -> PreTrainedTokenizerFast:
    """Load a tokenizer saved by `save_pretrained` (tokenizer.json only: no pickles)."""
    return PreTrainedTokenizerFast.from_pretrained(str(path))


def encode_lines(tok: PreTrainedTokenizerFast, text: str) -> list[int]:
    """Token ids of a multi-line answer, line by line with one newline token between lines.

    Training and constrained decoding both use this, so a line always has the same tokens.
    """
    newline = newline_id(tok)
    ids: list[int] = []
    for k, line in enumerate(text.split("\n")):
        if k:
            ids.append(newline)
        ids += tok.encode(line, add_special_tokens=False)
    return ids


def newline_id(tok: PreTrainedTokenizerFast) -> int:
    """The id of the newline token."""
    ids = tok.encode("\n", add_special_tokens=False)
    if len(ids) != 1:
        raise ValueError("the tokenizer has no single newline token")
    return ids[0]
