"""The AppliancePlan model: a Qwen2.5-VL-architecture model, built from a config (tiny CPU default, no
download) or loaded from a local checkpoint (`--base PATH`, e.g. Qwen2.5-VL-7B-Instruct), plus the small
image processor that turns images into the vision tower's patches.

The image processor is our own wrapper over transformers' PIL-only `Qwen2VLImageProcessorPil`
(`Qwen2_5_VLProcessor` needs torchvision): it resizes to a fixed square and reports how many vision
tokens the image takes, so prompts can hold exactly that many image-pad tokens.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import torch
from PIL import Image
from transformers import PreTrainedTokenizerFast, Qwen2_5_VLConfig, Qwen2_5_VLForConditionalGeneration, Qwen2VLImageProcessorPil

from mage_cli.errors import MageError
from mage_cli.train.tokenizer import IMAGE_PAD, VIDEO_PAD, VISION_END, VISION_START


class ModelError(MageError):
    """A model cannot be built or loaded."""


@dataclass(frozen=True)
class ModelSize:
    """The sizes of a model built from a config."""

    hidden: int = 256
    layers: int = 4
    heads: int = 4
    kv_heads: int = 2
    intermediate: int = 768
    vision_hidden: int = 128
    vision_depth: int = 2
    image_size: int = 112  # pixels per side fed to the vision tower (a multiple of 28)


PRESETS: dict[str, ModelSize] = {
    "tiny": ModelSize(),
    "micro": ModelSize(hidden=128, layers=2, heads=4, kv_heads=2, intermediate=384, vision_hidden=64,
                       vision_depth=1, image_size=56),
    "small": ModelSize(hidden=512, layers=8, heads=8, kv_heads=4, intermediate=1536, vision_hidden=256,
                       vision_depth=4, image_size=224),
}


def build_config(size: ModelSize, tok: PreTrainedTokenizerFast) -> Qwen2_5_VLConfig:
    """A Qwen2.5-VL config of the given size over our tokenizer's vocabulary."""
    head_dim = size.hidden // size.heads
    section = head_dim // 2
    mrope = [section - 2 * (section // 3), section // 3, section // 3]  # temporal, height, width halves
    ids = {name: tok.convert_tokens_to_ids(token) for name, token in
           (("image", IMAGE_PAD), ("video", VIDEO_PAD), ("start", VISION_START), ("end", VISION_END))}
    return Qwen2_5_VLConfig(
        text_config=dict(vocab_size=len(tok), hidden_size=size.hidden, intermediate_size=size.intermediate,
                         num_hidden_layers=size.layers, num_attention_heads=size.heads,
                         num_key_value_heads=size.kv_heads, max_position_embeddings=8192,
                         rope_scaling={"type": "mrope", "mrope_section": mrope}, tie_word_embeddings=True,
                         bos_token_id=tok.eos_token_id, eos_token_id=tok.eos_token_id,
                         pad_token_id=tok.pad_token_id),
        vision_config=dict(depth=size.vision_depth, hidden_size=size.vision_hidden,
                           intermediate_size=2 * size.vision_hidden, num_heads=4, out_hidden_size=size.hidden,
                           patch_size=14, spatial_merge_size=2, temporal_patch_size=2, window_size=112,
                           fullatt_block_indexes=[size.vision_depth - 1]),
        image_token_id=ids["image"], video_token_id=ids["video"], vision_start_token_id=ids["start"],
        vision_end_token_id=ids["end"], bos_token_id=tok.eos_token_id, eos_token_id=tok.eos_token_id,
        pad_token_id=tok.pad_token_id, tie_word_embeddings=True,
    )


def build_model(size: ModelSize, tok: PreTrainedTokenizerFast, seed: int) -> Qwen2_5_VLForConditionalGeneration:
    """A freshly initialised model (deterministic in `seed`)."""
    torch.manual_seed(seed)
    return Qwen2_5_VLForConditionalGeneration(build_config(size, tok))


def load_model(path: Path | str, dtype: torch.dtype | None = None) -> Qwen2_5_VLForConditionalGeneration:
    """Load a checkpoint directory (safetensors only: pickled weights are refused)."""
    folder = Path(path)
    if not (folder / "config.json").exists():
        raise ModelError(f"{folder} is not a model directory (no config.json)",
                         fix="pass a folder written by `mage train` or a local Qwen2.5-VL checkpoint")
    if not list(folder.glob("*.safetensors")):
        raise ModelError(f"{folder} has no .safetensors weights",
                         fix="convert the checkpoint to safetensors; pickled weights are not loaded")
    return Qwen2_5_VLForConditionalGeneration.from_pretrained(str(folder), dtype=dtype, use_safetensors=True)


class ImageInputs:
    """Images to vision-tower patches at a fixed square size, and their token counts."""

    def __init__(self, image_size: int) -> None:
        if image_size % 28:
            raise ModelError(f"image size {image_size} is not a multiple of 28",
                             fix="choose 56, 112, 224, ... (patch 14 x merge 2)")
        self.image_size = image_size
        self.processor = Qwen2VLImageProcessorPil(min_pixels=image_size ** 2, max_pixels=image_size ** 2,
                                                  patch_size=14, merge_size=2, temporal_patch_size=2)
        self.tokens_per_image = (image_size // 28) ** 2

    def __call__(self, paths: Sequence[str]) -> dict[str, Any]:
        """`pixel_values` and `image_grid_thw` for the images at `paths`, in order."""
        images = []
        for path in paths:
            with Image.open(path) as im:
                images.append(im.convert("RGB").resize((self.image_size, self.image_size), Image.BICUBIC))
        return dict(self.processor(images=images, return_tensors="pt"))
