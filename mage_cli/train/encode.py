"""Samples to token ids and batches: the prompt, the answer marker, the answer, end of text.

The loss covers the answer tokens and the closing end-of-text only. An image slot in a prompt becomes
vision-start, one image-pad token per vision token, vision-end, as Qwen2.5-VL expects.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import torch
from transformers import PreTrainedTokenizerFast

from mage_cli.train.model import ImageInputs
from mage_cli.train.prompts import IMAGE_SLOT
from mage_cli.train.samples import Sample
from mage_cli.train.tokenizer import ANSWER, IMAGE_PAD, VISION_END, VISION_START, encode_lines

IGNORE = -100


@dataclass(frozen=True)
class Encoded:
    """One sample as ids, with the number of prompt tokens (including the answer marker)."""

    ids: list[int]
    prompt_length: int
    images: tuple[str, ...]


class Encoder:
    """Turns prompts and samples into ids, and lists of encoded samples into model batches."""

    def __init__(self, tok: PreTrainedTokenizerFast, images: ImageInputs, max_length: int = 1024) -> None:
        self.tok = tok
        self.images = images
        self.max_length = max_length
        self.answer_id = tok.convert_tokens_to_ids(ANSWER)
        self.pad_ids = [tok.convert_tokens_to_ids(VISION_START)] + \
            [tok.convert_tokens_to_ids(IMAGE_PAD)] * images.tokens_per_image + [tok.convert_tokens_to_ids(VISION_END)]

    def prompt_ids(self, prompt: str, images: int) -> list[int]:
        """The prompt's ids followed by the answer marker, each image slot expanded to vision tokens."""
        pieces = prompt.split(IMAGE_SLOT)
        if len(pieces) - 1 != images:
            raise ValueError(f"{len(pieces) - 1} image slot(s) in the prompt for {images} image(s)")
        ids: list[int] = []
        for k, piece in enumerate(pieces):
            if k:
                ids += self.pad_ids
            ids += self.tok.encode(piece, add_special_tokens=False)
        return ids + [self.answer_id]

    def sample(self, sample: Sample) -> Encoded | None:
        """A training sample's ids, or None when it does not fit `max_length`."""
        prompt = self.prompt_ids(sample.prompt, len(sample.images))
        answer = encode_lines(self.tok, sample.answer) + [self.tok.eos_token_id]
        ids = prompt + answer
        if len(ids) > self.max_length:
            return None
        return Encoded(ids, len(prompt), sample.images)

    def batch(self, items: Sequence[Encoded]) -> dict[str, Any]:
        """Right-padded input ids, attention mask, labels (answer only) and image tensors."""
        width = max(len(item.ids) for item in items)
        pad = self.tok.pad_token_id
        input_ids = torch.full((len(items), width), pad, dtype=torch.long)
        labels = torch.full((len(items), width), IGNORE, dtype=torch.long)
        mask = torch.zeros((len(items), width), dtype=torch.long)
        for row, item in enumerate(items):
            n = len(item.ids)
            input_ids[row, :n] = torch.tensor(item.ids)
            mask[row, :n] = 1
            labels[row, item.prompt_length:n] = torch.tensor(item.ids[item.prompt_length:])
        batch: dict[str, Any] = {"input_ids": input_ids, "attention_mask": mask, "labels": labels}
        paths = [path for item in items for path in item.images]
        if paths:
            batch.update(self.images(paths))
        return batch

    def prompt_batch(self, prompt: str, images: Sequence[str] = ()) -> dict[str, Any]:
        """One prompt ready for `generate`."""
        ids = self.prompt_ids(prompt, len(images))
        batch: dict[str, Any] = {"input_ids": torch.tensor([ids]), "attention_mask": torch.ones((1, len(ids)), dtype=torch.long)}
        if images:
            batch.update(self.images(list(images)))
        return batch
