"""The Python module end to end: plan, validate and simulate, errors as InputError, the GIL
released while planning (python/CMakeLists.txt runs this with ctest)."""

import json
import os
import pathlib
import subprocess
import threading
import time
import unittest

import fabplan

SOURCE = pathlib.Path(os.environ.get("FABPLAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
HOUSE = SOURCE / "examples" / "duplo" / "house.ldr"
HOUSE_SCENE = SOURCE / "examples" / "duplo" / "house-scene.ldr"
# The paper's search without its two prunings, on a scattered house: this many situations take
# about a fifth of a second.
LONG_PLAN = dict(scatter=1, config="paper", deadlock_prediction=False, bottom_up=False, max_states=20000)


class Plan(unittest.TestCase):
    def test_the_built_in_house_is_buildable_and_its_plan_is_the_plan_document(self):
        result = fabplan.plan("@house.ldr")
        self.assertEqual(result["status"], "solved")
        self.assertTrue(result["buildable"])
        self.assertEqual(result["reason"], "")
        document = result["plan"]
        self.assertEqual(document["schema"], "fabplan.plan/1")
        self.assertEqual(len(document["steps"]), result["steps"])
        self.assertEqual(sum(s["action"] == "pick" for s in document["steps"]), result["picks"])
        self.assertGreater(result["statistics"]["expanded"], 0)
        self.assertEqual(document["generator"], "fabplan " + fabplan.__version__)

    def test_a_path_and_its_text_give_the_same_steps(self):
        from_path = fabplan.plan(HOUSE, scene=HOUSE_SCENE)
        from_text = fabplan.plan(ldraw=HOUSE.read_text(), name="house", scene=str(HOUSE_SCENE))
        self.assertEqual(from_path["plan"]["steps"], from_text["plan"]["steps"])

    def test_bricks_as_dicts_tuples_or_objects_plan_from_feeders(self):
        class Brick:
            def __init__(self, h, w, x, y, z):
                self.h, self.w, self.x, self.y, self.z = h, w, x, y, z

        bricks = [{"h": 2, "w": 4, "x": 0, "y": 0, "z": 0}, (2, 4, 0, 4, 0), Brick(2, 4, 0, 2, 1)]
        result = fabplan.plan(bricks=bricks, feeders="auto")
        self.assertTrue(result["buildable"], result["reason"])
        self.assertEqual(result["picks"], 3)

    def test_a_brick_that_hangs_from_the_one_above_is_not_buildable_and_says_why(self):
        # The 2x2 on layer 1 has nothing below it, only the 2x4 of layer 2 above it.
        bricks = [(2, 4, 0, 0, 0), (2, 4, 0, 0, 1), (2, 4, 0, 2, 2), (2, 2, 0, 4, 1)]
        result = fabplan.plan(bricks=bricks, feeders="auto")
        self.assertFalse(result["buildable"])
        self.assertEqual(result["status"], "no_plan")
        self.assertNotEqual(result["reason"], "")

    def test_a_state_limit_stops_the_search_with_its_statistics(self):
        result = fabplan.plan("@house.ldr", max_states=3)
        self.assertEqual(result["status"], "limit_reached")
        self.assertFalse(result["buildable"])
        self.assertEqual(result["statistics"]["expanded"], 3)


class Errors(unittest.TestCase):
    def test_a_bad_ldraw_line_names_the_text_its_line_and_the_reason(self):
        text = HOUSE.read_text().splitlines()
        text.insert(2, "1 4 0 0 0 1 0 0 0 1 0 0 0 1")  # too few fields for a part line
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan(ldraw="\n".join(text), name="house-text", scene=HOUSE_SCENE)
        error = caught.exception
        self.assertIsInstance(error, ValueError)
        self.assertEqual(error.file, "house-text")
        self.assertEqual(error.line, 3)
        self.assertNotEqual(error.reason, "")
        self.assertIn("house-text:3:", str(error))

    def test_the_same_message_as_the_programs_exit_20(self):
        bad = "2x4 (0,0,0)\n3x3 (0,4,0)\n"
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan(ldraw=bad, name="bad.txt", feeders="auto")
        program = SOURCE / "build" / "release" / "fabplan"
        if program.exists():
            path = pathlib.Path(self.id() + ".txt")
            path.write_text(bad)
            try:
                run = subprocess.run([str(program), "plan", str(path), "--feeders", "auto"], capture_output=True,
                                     text=True)
            finally:
                path.unlink()
            self.assertEqual(run.returncode, 20)
            self.assertIn(caught.exception.reason, run.stderr)
        self.assertEqual((caught.exception.file, caught.exception.line), ("bad.txt", 2))

    def test_every_bad_line_is_in_problems(self):
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan(ldraw="2x4 (0,0,0)\n3x3 (0,4,0)\n3x5 (0,8,0)\n", name="two-bad", feeders="auto")
        self.assertEqual([(f, l) for f, l, _ in caught.exception.problems], [("two-bad", 2), ("two-bad", 3)])

    def test_a_brick_that_is_not_h_w_x_y_z_names_its_index(self):
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan(bricks=[(2, 4, 0, 0, 0), {"h": 2, "w": 4}], feeders="auto")
        self.assertEqual((caught.exception.file, caught.exception.line), ("bricks", 2))
        self.assertIn("bricks[1]", caught.exception.reason)

    def test_a_brick_that_floats_is_bad_input(self):
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan(bricks=[(2, 4, 0, 0, 0), (2, 4, 8, 8, 1)], feeders="auto")
        self.assertIn("floats", caught.exception.reason)

    def test_a_missing_file_and_an_unknown_option_value(self):
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.plan("no-such-model.ldr", feeders="auto")
        self.assertEqual(caught.exception.file, "no-such-model.ldr")
        with self.assertRaises(fabplan.InputError):
            fabplan.plan("@house.ldr", config="fastest")

    def test_one_model_exactly(self):
        with self.assertRaises(TypeError):
            fabplan.plan()
        with self.assertRaises(TypeError):
            fabplan.plan("@house.ldr", ldraw="0 x")


class ValidateAndSimulate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.result = fabplan.plan("@house.ldr")

    def test_a_plan_from_plan_is_valid(self):
        check = fabplan.validate(self.result)
        self.assertTrue(check["valid"], check["message"])
        self.assertTrue(check["message"].startswith("VALID"))

    def test_a_plan_with_two_steps_swapped_is_not_and_names_the_step(self):
        document = json.loads(json.dumps(self.result["plan"]))
        steps = document["steps"]
        steps[0], steps[2] = steps[2], steps[0]
        for number, step in enumerate(steps, 1):
            step["index"] = number
        check = fabplan.validate(document)
        self.assertFalse(check["valid"])
        self.assertGreater(check["step"], 0)

    def test_a_plan_file_validates_and_simulates_by_path(self):
        path = pathlib.Path(self.id() + ".json")
        path.write_text(json.dumps(self.result["plan"]))
        try:
            self.assertTrue(fabplan.validate(path)["valid"])
            run = fabplan.simulate(path)
        finally:
            path.unlink()
        self.assertEqual(run["issues"], [])
        self.assertGreater(run["cycle_time_s"], 0)
        self.assertEqual(run["timeline"]["schema"], "fabplan.timeline/1")

    def test_a_plan_document_that_is_not_one_is_an_input_error(self):
        with self.assertRaises(fabplan.InputError) as caught:
            fabplan.simulate({"steps": []})
        self.assertEqual(caught.exception.file, "plan")


class Threads(unittest.TestCase):
    def test_the_gil_is_released_while_planning(self):
        # A thread that sleeps a millisecond at a time (which lets the GIL go) and counts: while
        # one long plan runs it can count only if the plan has let the GIL go too; holding it,
        # the thread could not wake up until the plan returned.
        ticks = [0]
        done = threading.Event()

        def tick():
            while not done.is_set():
                ticks[0] += 1
                time.sleep(0.001)

        ticker = threading.Thread(target=tick)
        ticker.start()
        try:
            before = ticks[0]
            start = time.perf_counter()
            fabplan.plan("@house.ldr", **LONG_PLAN)
            seconds = time.perf_counter() - start
            during = ticks[0] - before
        finally:
            done.set()
            ticker.join()
        self.assertGreater(seconds, 0.05, "the plan is too short to tell")
        self.assertGreater(during, 10, f"{during} ticks in {seconds:.3f} s")

    def test_threads_plan_alike(self):
        results = [None] * 4

        def run(k):
            results[k] = fabplan.plan("@house.ldr", scatter=k)["plan"]["steps"]

        threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in range(4):
            self.assertEqual(results[k], fabplan.plan("@house.ldr", scatter=k)["plan"]["steps"])


if __name__ == "__main__":
    unittest.main()
