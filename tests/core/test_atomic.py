"""wfm_core.atomic: outputs replaced whole or not at all, and a Ctrl-C that comes while
finished work is written held until it is written."""

from __future__ import annotations

import os
import signal
import threading

import pytest

from wfm_core.atomic import finish_before_interrupt, outputs_together


def test_a_ctrl_c_inside_the_block_is_held_until_the_block_ends(tmp_path):
    target = tmp_path / "out.csv"
    before = signal.getsignal(signal.SIGINT)
    with finish_before_interrupt() as held, outputs_together(target) as (tmp,):
        os.kill(os.getpid(), signal.SIGINT)  # handled before the next bytecode: no KeyboardInterrupt here
        tmp.write_text("every row\n")
    assert held == [signal.SIGINT]
    assert target.read_text() == "every row\n"
    assert signal.getsignal(signal.SIGINT) is before


def test_without_a_ctrl_c_nothing_is_held_and_outside_it_ctrl_c_interrupts():
    with finish_before_interrupt() as held:
        pass
    assert held == []
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        threading.Event().wait(1.0)  # the handler raises here at the latest


def test_off_the_main_thread_it_holds_nothing_and_changes_no_handler():
    seen = {}
    before = signal.getsignal(signal.SIGINT)

    def worker():
        with finish_before_interrupt() as held:
            seen["handler"] = signal.getsignal(signal.SIGINT)
        seen["held"] = held

    thread = threading.Thread(target=worker)
    thread.start()
    thread.join()
    assert seen == {"handler": before, "held": []}
