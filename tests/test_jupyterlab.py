"""The drop explorer in JupyterLab, where students open it, driven in a real headless Chromium.

Copies ``book/explorer.ipynb`` to a temporary folder (the repository's copy ships without
outputs or widget state and must stay so: JupyterLab saves what it runs), starts
``jupyter lab`` there on a free loopback port without token or browser, with this checkout's
``decel`` first on the kernel's path and every user folder of JupyterLab (settings,
workspaces, config, runtime) in the temporary folder. Its settings there turn off the lazy
rendering of cells (``windowingMode: "none"``: every cell's widgets are in the DOM) and the
news and update notifications that could cover the page. The test opens the notebook through
Selenium and Debian's chromedriver, runs all cells with JupyterLab's own command
(``notebook:run-all-cells``, reached through ``window.jupyterapp``, exposed by
``--LabApp.expose_app_in_browser``), waits for the drop explorer's widgets, moves its spring
slider with the arrow keys on its focused handle and checks that the readout, the slider's
value and the figure change; as the kernel handles the slider after every queued cell, it then
checks that no cell wrote an error or to stderr. The server and its kernel are always
terminated. All waits share one deadline of 300 s; each wait's time is printed (pytest shows it
when the test fails).

Chromium and chromedriver come from ``.ci/browser-deps``, run by the README's test command
before the tests; when they are missing the test fails under CI and is skipped elsewhere,
naming that command. Marked ``browser``. The browser, server and slider helpers are shared
with the Voila test (``tests/_browser.py``).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest
from _browser import (
    K_LABEL,
    READOUT_CSS,
    ROOT,
    check_slider_moves_readout,
    chromium_driver,
    free_port,
    require_browser,
    script_beside_python,
    selenium_or_fail,
    stop,
    wait_for_port,
    waiter,
)

pytestmark = pytest.mark.browser

NOTEBOOK = ROOT / "book" / "explorer.ipynb"
DEADLINE = 300.0  # all waits of the test together [s] (JupyterLab loads slowly on a busy machine)
#: user settings of JupyterLab for the test: (plugin's settings file, its values)
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false", "checkForUpdates": False, "doNotDisturbMode": True},
}
STDERR_CSS = '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]'
#: JupyterLab's application is started and shows the notebook (JavaScript)
APP_READY_JS = """
const app = window.jupyterapp;
return !!(app && app.shell && app.shell.currentWidget && app.shell.currentWidget.sessionContext);
"""
#: the open notebook's kernel is started and idle (JavaScript, for execute_script)
KERNEL_IDLE_JS = """
const app = window.jupyterapp;
const w = app && app.shell && app.shell.currentWidget;
const s = w && w.sessionContext;
return !!(s && s.isReady && s.session && s.session.kernel
          && s.session.kernel.status === 'idle' && w.content && w.content.widgets.length);
"""
WINDOWING_JS = "return window.jupyterapp.shell.currentWidget.content.notebookConfig.windowingMode;"
RUN_ALL_JS = "window.jupyterapp.commands.execute('notebook:run-all-cells');"


def _lab_home(tmp_path: Path) -> tuple[Path, dict[str, str]]:
    """The served folder (a copy of the notebook) and the server's environment."""
    served = tmp_path / "served"
    served.mkdir()
    shutil.copy2(NOTEBOOK, served / NOTEBOOK.name)
    settings = tmp_path / "lab-settings"
    for name, values in LAB_SETTINGS.items():
        path = settings / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values), encoding="utf8")
    env = dict(os.environ)
    env.update(
        JUPYTERLAB_SETTINGS_DIR=str(settings),
        JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "lab-workspaces"),
        JUPYTER_CONFIG_DIR=str(tmp_path / "jupyter-config"),
        JUPYTER_RUNTIME_DIR=str(tmp_path / "jupyter-runtime"),
        # this checkout's decel, whatever an editable install elsewhere points to
        PYTHONPATH=os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])]),
    )
    return served, env


def test_slider_moves_readout_in_jupyterlab(tmp_path):
    selenium_or_fail()
    from selenium.webdriver.common.by import By

    chromium, chromedriver = require_browser()
    shipped = NOTEBOOK.read_bytes()
    start = time.monotonic()
    deadline = start + DEADLINE
    port = free_port()
    served, env = _lab_home(tmp_path)
    cmd = script_beside_python("jupyter-lab", "jupyterlab") + [
        "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
        "--ServerApp.port_retries=0", f"--ServerApp.root_dir={served}",
        "--IdentityProvider.token=", "--ServerApp.password=", "--allow-root",
        "--LabApp.expose_app_in_browser=True",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        "--LabApp.news_url=None",
    ]
    log = tmp_path / "jupyter-lab.log"  # a file, not a pipe: a full pipe would block the server
    with log.open("w") as out:
        proc = subprocess.Popen(cmd, cwd=served, env=env, stdin=subprocess.DEVNULL, stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)
    driver = None
    try:
        wait_for_port(port, proc, deadline, "jupyter lab",
                      lambda: log.read_text(errors="replace"))
        driver = chromium_driver(chromium, chromedriver, tmp_path / "chromium", deadline)
        driver.get(f"http://127.0.0.1:{port}/lab/tree/{NOTEBOOK.name}")
        wait = waiter(driver, deadline, "JupyterLab", start=start)

        wait(lambda d: d.execute_script(APP_READY_JS), "JupyterLab's application")
        wait(lambda d: d.execute_script(KERNEL_IDLE_JS), "the notebook and its idle kernel")
        mode = driver.execute_script(WINDOWING_JS)
        assert mode == "none", f"JupyterLab ignored the test's settings (windowingMode {mode!r})"
        driver.execute_script(RUN_ALL_JS)

        def drop_output(d):
            """The drop explorer's output area: the first with its readout and k slider."""
            for out in d.find_elements(By.CSS_SELECTOR, ".jp-Cell .jp-OutputArea"):
                html = out.find_elements(By.CSS_SELECTOR, READOUT_CSS)
                if html and "peak payload acceleration" in html[0].text and any(
                        s.find_element(By.CSS_SELECTOR, ".widget-label").text == K_LABEL
                        for s in out.find_elements(By.CSS_SELECTOR, ".widget-slider")):
                    return out
            return None

        out = wait(drop_output, "the drop explorer's readout and k slider")
        k = next(s for s in out.find_elements(By.CSS_SELECTOR, ".widget-slider")
                 if s.find_element(By.CSS_SELECTOR, ".widget-label").text == K_LABEL)

        def readout():
            return out.find_elements(By.CSS_SELECTOR, READOUT_CSS)[0].text

        def image():
            return out.find_elements(By.CSS_SELECTOR, ".widget-image")[0].get_attribute("src")

        check_slider_moves_readout(wait, k, readout, image)
        # the kernel handled the slider after every cell (one queue): no cell wrote an error
        errors = [e.text[-500:] for e in driver.find_elements(By.CSS_SELECTOR, STDERR_CSS)]
        assert not errors, f"cells of the notebook wrote to stderr in JupyterLab: {errors}"
    finally:
        if driver is not None:
            driver.quit()
        stop(proc)
    assert proc.returncode is not None
    assert NOTEBOOK.read_bytes() == shipped, "the test changed book/explorer.ipynb"
