"""The "Export my session" button: the participant's folder as a zip, downloaded by the browser.

The zip is built in the kernel (``lsa.data.export``) and handed to the page as a data
URL: a tiny script clicks it once (one click for the participant), and the link stays on
screen in case the browser blocks the script. Nothing goes through the server's file
API, so it works alike in JupyterLab, on JupyterHub and in Voilà. The script remembers
each export it has started (``localStorage``), so re-rendering the notebook never
downloads it again.
"""

from __future__ import annotations

import base64
import html
import json
import secrets
from collections.abc import Callable

import ipywidgets as w

from lsa.data.export import archive_name, export_session
from lsa.data.logs import LogError

_CLICK = """
(() => {{
  const key = 'lsa-export-' + {token};
  if (window.localStorage.getItem(key)) return;
  window.localStorage.setItem(key, '1');
  const a = document.createElement('a');
  a.href = 'data:application/zip;base64,' + {data};
  a.download = {name};
  document.body.appendChild(a); a.click(); a.remove();
}})();
"""


class ExportButton:
    """``session()`` returns the running ``StudySession``, or None before one has begun."""

    def __init__(self, session: Callable[[], object]):
        self.session = session
        self.button = w.Button(description="Export my session", icon="download", layout={"width": "max-content"},
                               tooltip="download your logged trials as a zip, to hand in")
        self.link = w.HTML()
        self.script = w.Output(layout={"display": "none"})
        self.button.on_click(lambda _: self.export())
        self.widget = w.VBox([self.button, self.link, self.script])
        for widget, name in ((self.button, "lsa-study-export"), (self.link, "lsa-study-export-link")):
            widget.add_class(name)
        self.last: tuple[str, bytes] | None = None

    def export(self) -> tuple[str, bytes] | None:
        """Zip the session's completed trials and start the download; returns (file name, bytes)."""
        from IPython.display import Javascript, display

        session = self.session()
        if session is None:
            self.link.value = "<small>Begin a session first: there is nothing to export yet.</small>"
            return None
        logger = session.logger
        try:
            data = export_session(logger.folder, logger.study, logger.participant)
        except LogError as exc:
            self.link.value = f"<b style='color:#b00'>{html.escape(str(exc))}</b>"
            return None
        name = archive_name(logger.study, logger.participant)
        b64 = base64.b64encode(data).decode()
        trials = len(logger.completed_trials())
        self.link.value = (f"<small>{trials} trial(s), {len(data) / 1024:.0f} kB: "
                           f"<a download='{name}' href='data:application/zip;base64,{b64}'>{name}</a> "
                           f"(hand this file in)</small>")
        self.script.clear_output()
        with self.script:
            display(Javascript(_CLICK.format(token=json.dumps(secrets.token_hex(8)), data=json.dumps(b64),
                                             name=json.dumps(name))))
        self.last = (name, data)
        return self.last
