#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Monocular depth for colmap-dvp's depth-edge aligned prior.

Runs Depth Anything V2 (through Hugging Face transformers) over the images of
a COLMAP dense workspace and writes, per image <workspace>/images/<rel>.<ext>,

    <output>/<rel>.npy    float32 array of shape (H, W), the image's size,
                          relative inverse depth (larger = nearer) with
                          unknown scale and shift, as the relative
                          Depth Anything V2 models predict it.

`colmap dvp_prior_extractor` reads these maps (default folder
<workspace>/mono_depth, type inverse_depth) and aligns their scale and shift
to the SfM points itself. A metric Depth Anything V2 model predicts depth,
not inverse depth; the script then says so, and the extractor needs
--DvpPriors.mono_depth_type depth.

Examples:
    python3 tools/depth_anything_v2.py --workspace dense/
    python3 tools/depth_anything_v2.py --workspace dense/ \\
        --model /models/Depth-Anything-V2-Large-hf --device cuda
    # Plumbing test without downloads: a randomly initialised tiny model.
    python3 tools/depth_anything_v2.py --workspace dense/ --random-init-small

Needs torch, transformers, numpy and Pillow. Files are written to <path>.tmp
and renamed, so an interrupted run leaves no partial map; a rerun skips the
maps that exist unless --overwrite is given.
"""

import argparse
import os
import sys
import time

IMAGE_EXTENSIONS = {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".ppm",
                    ".pgm", ".webp"}


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Depth Anything V2 over a COLMAP dense workspace.")
    parser.add_argument("--workspace", required=True,
                        help="dense workspace with an images/ folder")
    parser.add_argument("--output", default=None,
                        help="output folder (default <workspace>/mono_depth)")
    parser.add_argument("--model",
                        default="depth-anything/Depth-Anything-V2-Large-hf",
                        help="Hugging Face model id or local folder")
    parser.add_argument("--random-init-small", action="store_true",
                        help="use a randomly initialised tiny Depth Anything "
                             "model (no download; output is meaningless, for "
                             "testing the plumbing only)")
    parser.add_argument("--device", default="auto",
                        help="auto, cpu, cuda or cuda:N (default auto)")
    parser.add_argument("--input-size", type=int, default=518,
                        help="network input size, the shorter side after "
                             "resizing, a multiple of 14 (default 518)")
    parser.add_argument("--fp16", action="store_true",
                        help="half precision on CUDA")
    parser.add_argument("--overwrite", action="store_true",
                        help="recompute maps that exist")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the random tiny model (default 0)")
    args = parser.parse_args(argv)
    if args.input_size <= 0 or args.input_size % 14 != 0:
        parser.error("--input-size must be a positive multiple of 14, not %d"
                     % args.input_size)
    return args


def find_images(images_dir):
    """Image paths relative to images_dir, sorted, subfolders included."""
    found = []
    for root, _, files in os.walk(images_dir):
        for name in files:
            if os.path.splitext(name)[1].lower() in IMAGE_EXTENSIONS:
                path = os.path.join(root, name)
                found.append(os.path.relpath(path, images_dir))
    return sorted(found)


def output_path(output_dir, rel_image_path):
    # view_000.png -> view_000.npy; the extractor looks for both
    # <name>.npy and <stem>.npy.
    return os.path.join(output_dir, os.path.splitext(rel_image_path)[0] + ".npy")


def build_random_small_model(args):
    import torch
    from transformers import (DepthAnythingConfig,
                              DepthAnythingForDepthEstimation, Dinov2Config)

    torch.manual_seed(args.seed)
    backbone = Dinov2Config(
        hidden_size=32,
        num_hidden_layers=4,
        num_attention_heads=2,
        intermediate_size=64,
        patch_size=14,
        image_size=args.input_size,
        out_features=["stage1", "stage2", "stage3", "stage4"],
        reshape_hidden_states=False,
    )
    config = DepthAnythingConfig(
        backbone_config=backbone,
        patch_size=14,
        reassemble_hidden_size=32,
        reassemble_factors=[4, 2, 1, 0.5],
        neck_hidden_sizes=[16, 32, 64, 64],
        fusion_hidden_size=32,
        head_hidden_size=16,
        depth_estimation_type="relative",
    )
    model = DepthAnythingForDepthEstimation(config)
    return model


def build_processor(args, model_id=None):
    if model_id is not None:
        from transformers import AutoImageProcessor
        try:
            processor = AutoImageProcessor.from_pretrained(model_id)
        except (OSError, ValueError):
            processor = None
        if processor is not None:
            # Keep the model's own preprocessing but honour --input-size.
            if hasattr(processor, "size") and isinstance(processor.size, dict):
                processor.size = {"height": args.input_size,
                                  "width": args.input_size}
            return processor
    # Depth Anything V2's preprocessing: the shorter side resized to the
    # input size, the other keeping the aspect ratio, both multiples of 14,
    # ImageNet normalisation.
    from transformers import DPTImageProcessor
    return DPTImageProcessor(
        do_resize=True,
        size={"height": args.input_size, "width": args.input_size},
        keep_aspect_ratio=True,
        ensure_multiple_of=14,
        resample=3,  # bicubic
        do_rescale=True,
        rescale_factor=1 / 255.0,
        do_normalize=True,
        image_mean=[0.485, 0.456, 0.406],
        image_std=[0.229, 0.224, 0.225],
    )


def select_device(name):
    import torch
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    device = torch.device(name)
    if device.type == "cuda" and not torch.cuda.is_available():
        sys.exit("error: --device %s requested but CUDA is not available; "
                 "use --device cpu" % name)
    return device


def save_npy_atomically(path, array):
    import numpy as np
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    tmp = path + ".tmp"
    try:
        with open(tmp, "wb") as handle:
            np.save(handle, array, allow_pickle=False)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def main(argv):
    args = parse_args(argv)
    images_dir = os.path.join(args.workspace, "images")
    if not os.path.isdir(images_dir):
        sys.exit("error: %s has no images/ folder; pass the dense workspace "
                 "that image_undistorter wrote" % args.workspace)
    output_dir = args.output or os.path.join(args.workspace, "mono_depth")
    images = find_images(images_dir)
    if not images:
        sys.exit("error: no images found in %s" % images_dir)
    todo = [rel for rel in images
            if args.overwrite or not os.path.exists(output_path(output_dir, rel))]
    print("%d images, %d to process, output in %s"
          % (len(images), len(todo), output_dir), flush=True)
    if not todo:
        return 0

    import numpy as np
    import torch
    import torch.nn.functional as F
    from PIL import Image

    device = select_device(args.device)
    if args.random_init_small:
        model = build_random_small_model(args)
        processor = build_processor(args)
        print("model: randomly initialised tiny Depth Anything (seed %d); its "
              "maps are for plumbing tests only" % args.seed, flush=True)
    else:
        from transformers import AutoModelForDepthEstimation
        try:
            model = AutoModelForDepthEstimation.from_pretrained(args.model)
        except OSError as error:
            sys.exit("error: cannot load model %s (%s). Pass --model with a "
                     "local folder holding config.json and the weights, or "
                     "--random-init-small for a plumbing test." % (args.model, error))
        processor = build_processor(args, args.model)
        print("model: %s" % args.model, flush=True)

    kind = getattr(model.config, "depth_estimation_type", "relative")
    if kind == "metric":
        print("note: %s is a metric model and predicts depth in metres, not "
              "inverse depth; run the extractor with "
              "--DvpPriors.mono_depth_type depth" % args.model, flush=True)

    dtype = torch.float16 if (args.fp16 and device.type == "cuda") else torch.float32
    model = model.to(device=device, dtype=dtype).eval()

    for index, rel in enumerate(todo, start=1):
        start = time.time()
        path = os.path.join(images_dir, rel)
        try:
            image = Image.open(path).convert("RGB")
        except OSError as error:
            sys.exit("error: cannot read image %s (%s)" % (path, error))
        width, height = image.size
        inputs = processor(images=image, return_tensors="pt")
        pixel_values = inputs["pixel_values"].to(device=device, dtype=dtype)
        with torch.inference_mode():
            predicted = model(pixel_values=pixel_values).predicted_depth
        # (1, h, w) at the network's resolution -> the image's size, pixel
        # centres aligned as the extractor's own resampling does.
        depth = F.interpolate(predicted.unsqueeze(1).float(),
                              size=(height, width), mode="bilinear",
                              align_corners=False)[0, 0]
        depth = depth.cpu().numpy().astype(np.float32)
        if not np.all(np.isfinite(depth)):
            sys.exit("error: the model produced NaN/inf for %s; try without "
                     "--fp16" % path)
        out = output_path(output_dir, rel)
        save_npy_atomically(out, depth)
        print("[%d/%d] %s -> %s (%dx%d, %.2f s, range %.4g..%.4g)"
              % (index, len(todo), rel, out, width, height,
                 time.time() - start, float(depth.min()), float(depth.max())),
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
