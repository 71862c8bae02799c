# The "Tessera" RenderEngine: exports the evaluated depsgraph (scene_export.py) into a temporary
# directory, runs `tessera render scene.json -o result.exr` as a subprocess (progress lines ->
# update_progress / update_stats, cancel -> SIGINT), and loads the multi-layer EXR into the
# render result: Combined, Blender's DiffCol / Normal / Depth passes and named Tessera passes.
#
# The EXR is read with OpenImageIO's Python module (Debian python3-openimageio): it returns the
# channels under the names Tessera wrote (R, G, B, albedo.R, mask.layer0, ...) as one numpy
# array, whereas RenderResult.load_from_file only fills passes whose EXR names follow Blender's
# own "Layer.Pass.Channel" scheme and silently skips the rest.

import json
import os
import queue
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time

import bpy
import numpy as np

from . import scene_export
from .properties import ADDON_ID

# Tessera EXR layer -> (Blender pass name, channel ids, pass type, EXR channel names).
BUILTIN_PASSES = {
    "albedo": ("DiffCol", "RGB", "COLOR", ("albedo.R", "albedo.G", "albedo.B")),
    "normal": ("Normal", "XYZ", "VECTOR", ("normal.X", "normal.Y", "normal.Z")),
    "depth": ("Depth", "Z", "VALUE", ("depth.Z",)),
}
NAMED_PASSES = {
    "mask": [("Mask Layer %d" % i, "X", "VALUE", ("mask.layer%d" % i,)) for i in range(5)],
    "ao": [("AO Mask", "X", "VALUE", ("ao.Y",))],
    "cavity": [("Cavity", "X", "VALUE", ("cavity.Y",))],
    "mip_level": [("MIP Level", "X", "VALUE", ("mip_level.Y",))],
    "anisotropy": [("Anisotropy", "X", "VALUE", ("anisotropy.Y",))],
}
PREVIEW_CHANNELS = {"ao": "ao.Y", "cavity": "cavity.Y", "mask1": "mask.layer1",
                    "mask2": "mask.layer2", "mask3": "mask.layer3", "mask4": "mask.layer4"}
_PROGRESS = re.compile(r"render:\s*(\d+)%.*eta\s+(\S+)")

# The last CLI run: exit status, the exported scene's path and, after a cancel, the seconds
# from SIGINT to the exit (read by the tests).
last_run = {}
# Tests set this to get the Combined pass as stored in the render result (rows bottom up) in
# last_run["combined"]: saving the Render Result image goes through Blender's colour
# management, which may round the last bit.
keep_combined = False


def should_stop(engine):
    """Whether the user cancelled the render (a test replaces this to cancel on a timer)."""
    return engine.test_break()


class TesseraError(Exception):
    """A failure shown in Blender's report instead of a traceback."""


def _repo_binary():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.normpath(os.path.join(here, "..", "..", "..", "build", "bin", "tessera"))


def find_binary(context=None):
    """The `tessera` executable: the preference, else PATH, else the repository's build."""
    preferences = (context or bpy.context).preferences
    addon = preferences.addons.get(ADDON_ID)
    configured = addon.preferences.binary if addon is not None else ""
    if configured:
        path = bpy.path.abspath(configured)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
        raise TesseraError(f"Tessera binary '{path}' (add-on preferences) does not exist or is "
                           "not executable")
    found = shutil.which("tessera")
    if found:
        return found
    repo = _repo_binary()
    if os.path.isfile(repo) and os.access(repo, os.X_OK):
        return repo
    raise TesseraError("Tessera binary not found: set its path in Preferences > Add-ons > "
                       f"Tessera, put `tessera` on PATH or build {repo}")


def _reader(stream, lines):
    for line in iter(stream.readline, ""):
        lines.put(line.rstrip("\r\n"))
    stream.close()


def read_exr(path):
    """(channel names, float32 array (height, width, channels), top row first)."""
    try:
        import OpenImageIO as oiio
    except ImportError:
        raise TesseraError("Python module OpenImageIO is missing (Debian: apt-get install "
                           "python3-openimageio)")
    image = oiio.ImageInput.open(path)
    if image is None:
        raise TesseraError(f"cannot read {path}: {oiio.geterror()}")
    try:
        spec = image.spec()
        pixels = image.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
        names = list(spec.channelnames)
    finally:
        image.close()
    return names, np.asarray(pixels, dtype=np.float32).reshape(
        spec.height, spec.width, spec.nchannels)


class TesseraRenderEngine(bpy.types.RenderEngine):
    bl_idname = "TESSERA"
    bl_label = "Tessera"
    bl_use_preview = False
    bl_use_postprocess = True
    bl_use_shading_nodes_custom = False

    def update_render_passes(self, scene=None, renderlayer=None):
        for blender_pass, channels, kind in self._passes(scene, renderlayer):
            self.register_pass(scene, renderlayer, blender_pass, len(channels), channels, kind)

    @staticmethod
    def _passes(scene, view_layer):
        passes = [("Combined", "RGBA", "COLOR")]
        for aov in scene_export.output_aovs(scene, view_layer):
            if aov in BUILTIN_PASSES:
                passes.append(BUILTIN_PASSES[aov][:3])
            for named in NAMED_PASSES.get(aov, []):
                passes.append(named[:3])
        return passes

    def render(self, depsgraph):
        try:
            self._render(depsgraph)
        except (TesseraError, scene_export.ExportError) as error:
            self.report({"ERROR"}, f"Tessera: {error}")
        except OSError as error:
            self.report({"ERROR"}, f"Tessera: {error}")

    def _render(self, depsgraph):
        binary = find_binary()
        directory = tempfile.mkdtemp(prefix="tessera-blender-")
        try:
            self.update_stats("", "Tessera: exporting the scene")
            desc, warnings = scene_export.export_scene(depsgraph, directory)
            for warning in warnings:
                self.report({"WARNING"}, f"Tessera: {warning}")
            scene_path = os.path.join(directory, "scene.json")
            with open(scene_path, "w", encoding="utf-8") as file:
                json.dump(desc, file, indent=1)
                file.write("\n")
            exr = os.path.join(directory, "result.exr")
            status = self._run(binary, scene_path, exr)
            last_run["scene_path"] = scene_path  # kept with TESSERA_BLENDER_KEEP_EXPORT
            if os.path.isfile(exr):
                self._load(depsgraph, exr)
            elif status != 0 and not should_stop(self):
                raise TesseraError("the render wrote no image")
        finally:
            if not os.environ.get("TESSERA_BLENDER_KEEP_EXPORT"):
                scene_export.clear_directory(directory)

    def _run(self, binary, scene_path, exr):
        """Run the CLI; return its exit status (errors raise, cancelling sends SIGINT)."""
        command = [binary, "render", scene_path, "-o", exr]
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, text=True, errors="replace")
        lines = queue.Queue()
        thread = threading.Thread(target=_reader, args=(process.stdout, lines), daemon=True)
        thread.start()
        output = []
        interrupted = False
        while True:
            try:
                line = lines.get(timeout=0.05)
            except queue.Empty:
                line = None
            if line is not None:
                output.append(line)
                self._progress(line)
            if not interrupted and process.poll() is None and should_stop(self):
                process.send_signal(signal.SIGINT)
                interrupted = True
                signalled = time.monotonic()
                deadline = signalled + 5.0
            if interrupted and process.poll() is None and time.monotonic() > deadline:
                process.kill()
            if process.poll() is not None and line is None and not thread.is_alive():
                break
        status = process.wait()
        last_run.clear()
        last_run["status"] = status
        if interrupted:
            last_run["cancel_seconds"] = time.monotonic() - signalled
        if status == 2 or status == 1 or status < 0 and not interrupted:
            message = "; ".join(text for text in output if text and not _PROGRESS.match(text))
            raise TesseraError(message[-2000:] or f"tessera exited with status {status}")
        for line in output:
            if "warning" in line.lower():
                self.report({"WARNING"}, f"Tessera: {line}")
        return status

    def _progress(self, line):
        match = _PROGRESS.match(line)
        if match:
            self.update_progress(int(match.group(1)) / 100.0)
            self.update_stats("", f"Tessera: rendering {match.group(1)}%, "
                              f"{match.group(2)} left")
        elif line.startswith("rendering") or line.startswith("interrupted"):
            self.update_stats("", "Tessera: " + line)

    def _load(self, depsgraph, exr):
        scene = depsgraph.scene
        view_layer = depsgraph.view_layer
        names, pixels = read_exr(exr)
        # With a render border the EXR holds the region only (its data window), and Blender's
        # render result is that rectangle too, at offset (0, 0), with crop to border on or off.
        width, height = scene_export.resolution(scene)
        region = scene_export.render_region(scene)
        if region is not None:
            width, height = region[2] - region[0], region[3] - region[1]
        if pixels.shape[:2] != (height, width):
            raise TesseraError(f"image is {pixels.shape[1]}x{pixels.shape[0]}, expected "
                               f"{width}x{height}")
        pixels = pixels[::-1]  # Blender's rows go bottom up

        def channels(channel_names):
            return np.stack([pixels[:, :, names.index(c)] for c in channel_names], axis=-1)

        preview = scene.tessera.preview_aov
        if preview != "none" and PREVIEW_CHANNELS[preview] in names:
            grey = channels((PREVIEW_CHANNELS[preview],))
            rgb = np.repeat(grey, 3, axis=-1)
        else:
            rgb = channels(("R", "G", "B"))
        combined = np.concatenate([rgb, np.ones((height, width, 1), np.float32)], axis=-1)
        result = self.begin_result(0, 0, width, height, layer=view_layer.name)
        try:
            layer = result.layers[0]
            _set_pass(layer.passes["Combined"], combined)
            if keep_combined:
                stored = np.empty((width * height, 4), dtype=np.float32)
                layer.passes["Combined"].rect.foreach_get(stored)
                last_run["combined"] = stored.reshape(combined.shape)
            for aov in scene_export.output_aovs(scene, view_layer):
                entries = [BUILTIN_PASSES[aov]] if aov in BUILTIN_PASSES else \
                    NAMED_PASSES.get(aov, [])
                for blender_pass, _, _, exr_channels in entries:
                    render_pass = layer.passes.find_by_name(blender_pass, "")
                    if render_pass is not None and all(c in names for c in exr_channels):
                        _set_pass(render_pass, _to_blender_pass(aov, channels(exr_channels)))
        finally:
            self.end_result(result)


def _to_blender_pass(aov, values):
    """Tessera's AOV in Blender's conventions: Z-up normals, 1e10 depth where nothing was hit."""
    if aov == "normal":
        # Tessera (x, y, z) = Blender (x, z, -y), so Blender's (x, y, z) = (x, -z, y).
        return np.stack([values[..., 0], -values[..., 2], values[..., 1]], axis=-1)
    if aov == "depth":
        return np.where(values > 0.0, values, np.float32(1e10))
    return values


def _set_pass(render_pass, values):
    values = np.ascontiguousarray(values, dtype=np.float32)
    render_pass.rect.foreach_set(values.reshape(-1, values.shape[-1]))


classes = (TesseraRenderEngine,)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
