#!/usr/bin/env python3
"""End-to-end RenderDoc capture test.

1. Runs `renderdoccmd capture` on the real salamander binary in headless mode with `--capture`, opens
   the .rdc through RenderDoc's Python module (python3-renderdoc) and asserts that every render-graph
   pass label appears as an action/marker and that the G-buffer images appear by their debug names.
2. Runs the same checks on a capture made by gpu_tests' CaptureTest (plain Vulkan through
   stats::RenderDocCapture), which works on every driver.

RenderDoc 1.24 hides Vulkan 1.3 and bufferDeviceAddress on drivers without
bufferDeviceAddressCaptureReplay (lavapipe in Mesa 22.3); Salamander then drives the device as Vulkan 1.2
with extensions and reads vertices from a descriptor (src/gpu/device_features.h), so step 1 runs on
lavapipe too. Any failure exits 1.

Usage: check_capture.py SALAMANDER_BINARY GPU_TESTS_BINARY OUTPUT_DIRECTORY
Exit code 77 (ctest SKIP_RETURN_CODE) when renderdoccmd or the renderdoc module is missing.
"""
import os
import shutil
import subprocess
import sys

SKIP = 77
# Debian's python3-renderdoc installs renderdoc.so for the system interpreter only.
SYSTEM_MODULE_DIRECTORY = "/usr/lib/python3/dist-packages"

PASS_LABELS = ["shadow cascades", "depth prepass", "gbuffer", "lighting", "skybox", "tonemap"]
IMAGE_NAMES = ["gbuffer albedo", "gbuffer normal", "gbuffer roughness-metallic", "depth"]


def import_renderdoc():
    try:
        import renderdoc  # noqa: F401
    except ImportError:
        if SYSTEM_MODULE_DIRECTORY not in sys.path and os.path.isdir(SYSTEM_MODULE_DIRECTORY):
            sys.path.append(SYSTEM_MODULE_DIRECTORY)
        try:
            import renderdoc  # noqa: F401
        except ImportError:
            return None
    import renderdoc
    return renderdoc


def run_captured(arguments, environment=None):
    command = ["renderdoccmd", "capture", "-w", *arguments]
    print("running:", " ".join(command), flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600,
                            env=dict(os.environ, **(environment or {})))
    print(result.stdout, flush=True)
    return result


def clean(directory: str) -> None:
    os.makedirs(directory, exist_ok=True)
    for name in os.listdir(directory):
        if name.endswith(".rdc"):
            os.remove(os.path.join(directory, name))


def capture_salamander(binary: str, directory: str) -> str:
    rdc = os.path.join(directory, "cap.rdc")
    result = run_captured(["-c", os.path.join(directory, "cap"), binary, "--headless", "--frames", "2", "--size",
                           "128x72", "--out", os.path.join(directory, "cap.png"), "--capture", rdc])
    if "lacks the required feature" in result.stdout:
        raise AssertionError("salamander refused the device RenderDoc presents")
    if "not running under RenderDoc" in result.stdout:
        raise AssertionError("salamander did not find RenderDoc although renderdoccmd launched it")
    if result.returncode != 0:
        raise AssertionError(f"renderdoccmd capture of salamander exited with {result.returncode}")
    if "RenderDoc capture written to" not in result.stdout:
        raise AssertionError("salamander did not report a written capture")
    if not os.path.isfile(rdc):
        raise AssertionError(f"{rdc} was not written (found: {os.listdir(directory)})")
    return rdc


def capture_synthetic(gpu_tests: str, directory: str) -> str:
    rdc = os.path.join(directory, "synthetic.rdc")
    name = "CaptureTest.CapturesPassLabelsAndImageNamesUnderRenderDoc"
    result = run_captured(["-c", os.path.join(directory, "synthetic"), gpu_tests, f"--gtest_filter={name}"],
                          {"SALAMANDER_CAPTURE_TEST_OUTPUT": rdc})
    if result.returncode != 0 or "[  PASSED  ] 1 test" not in result.stdout:
        raise AssertionError(f"{name} failed under renderdoccmd (exit {result.returncode})")
    if not os.path.isfile(rdc):
        raise AssertionError(f"{rdc} was not written (found: {os.listdir(directory)})")
    return rdc


def action_names(rd, controller):
    structured = controller.GetStructuredFile()
    names = []

    def walk(actions):
        for action in actions:
            names.append(action.GetName(structured))
            walk(action.children)

    walk(controller.GetRootActions())
    return names


def inspect(rd, rdc: str) -> None:
    print("inspecting", rdc, flush=True)
    capture_file = rd.OpenCaptureFile()
    result = capture_file.OpenFile(rdc, "", None)
    if result != rd.ResultCode.Succeeded:
        raise AssertionError(f"cannot open {rdc}: {result}")
    if not capture_file.LocalReplaySupport():
        raise AssertionError("this RenderDoc cannot replay the capture locally")
    result, controller = capture_file.OpenCapture(rd.ReplayOptions(), None)
    if result != rd.ResultCode.Succeeded:
        raise AssertionError(f"cannot replay {rdc}: {result}")
    try:
        names = action_names(rd, controller)
        resources = [resource.name for resource in controller.GetResources()]
        print(f"{len(names)} actions/markers: {names}")
        print(f"{len(resources)} named resources, images among them: "
              f"{[name for name in resources if 'gbuffer' in name or name == 'depth']}")
        missing_labels = [label for label in PASS_LABELS if label not in names]
        missing_images = [name for name in IMAGE_NAMES if name not in resources]
        if missing_labels:
            raise AssertionError(f"pass labels missing from the capture: {missing_labels}")
        if missing_images:
            raise AssertionError(f"images missing from the capture: {missing_images}")
    finally:
        controller.Shutdown()
    capture_file.Shutdown()


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    salamander, gpu_tests, directory = sys.argv[1:]
    if shutil.which("renderdoccmd") is None:
        print("SKIPPED: renderdoccmd is not installed (Debian: renderdoccmd)")
        return SKIP
    rd = import_renderdoc()
    if rd is None:
        print(f"SKIPPED: the renderdoc Python module is missing (Debian: python3-renderdoc, for {sys.executable})")
        return SKIP
    clean(directory)
    rd.InitialiseReplay(rd.GlobalEnvironment(), [])
    try:
        inspect(rd, capture_salamander(salamander, directory))
        print("OK: salamander's capture has every pass label and G-buffer image")
        inspect(rd, capture_synthetic(gpu_tests, directory))
        print("OK: the capture path (stats::RenderDocCapture) records every pass label and image name")
    except AssertionError as failure:
        print("FAILED:", failure, flush=True)
        return 1
    finally:
        rd.ShutdownReplay()
    return 0


if __name__ == "__main__":
    sys.exit(main())
