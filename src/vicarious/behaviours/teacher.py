"""The GMMH teacher as a demonstrator: it classifies its state, shouts the behaviour, executes it.

GMMH §5: "at every step the teacher: transforms the raw data into a state vector;
classifies the state vector into a state (using its decision tree); 'shouts' the
corresponding behaviour to the learner; executes the behaviour." A learner robot
in the twin corridor, if there is one, executes the shouted behaviour too.
"""

from __future__ import annotations

from vicarious.behaviours.demonstrator import NO_SIGNAL, Decision
from vicarious.behaviours.foraging import Behaviour, ForagingAgent, correct_behaviour
from vicarious.world import IDLE, Action, World

__all__ = ["BEHAVIOUR_LABELS", "ForagingTeacher"]

#: Labels of a foraging demonstration: the behaviour names of GMMH Table 1.
BEHAVIOUR_LABELS = tuple(b.name for b in Behaviour)


class ForagingTeacher:
    """Teacher (robot ``robot``) and, optionally, learners that execute its shout.

    Args:
        name: Scenario name.
        robot: The teacher's robot index.
        learners: Robot indices that execute the shouted behaviour (GMMH §5).
        stop_after: End the episode once this behaviour has been shouted and is over
            (setup B's incomplete episodes stop after PICK_UP_FOOD, GMMH §5);
            ``None`` runs until the teacher's room is cleared of food.
    """

    labels = BEHAVIOUR_LABELS

    def __init__(
        self,
        name: str = "gmmh-teacher",
        robot: int = 0,
        learners: tuple[int, ...] = (),
        stop_after: Behaviour | None = None,
    ) -> None:
        self.name = name
        self.robot = robot
        self.learners = learners
        self.stop_after = stop_after
        self.teacher = ForagingAgent(robot)
        self.followers = [ForagingAgent(i) for i in learners]
        self._seen_stop = False

    def reset(self, world: World) -> None:
        """Forget what the robots identified."""
        self.teacher.reset()
        for agent in self.followers:
            agent.reset()
        self._seen_stop = False

    def _cleared(self, world: World) -> bool:
        room = world.robots[self.robot].room
        return all(world.objects[j].collected for j in world.objects_in_room(room))

    def decide(self, world: World) -> Decision:
        """Shout the tree's behaviour for the teacher's state and execute it."""
        shout = correct_behaviour(self.teacher.state(world))
        if self.stop_after is not None:
            if shout is self.stop_after:
                self._seen_stop = True
            elif self._seen_stop:
                return Decision(self._idle(world), shout.name, NO_SIGNAL, done=True)
        if self._cleared(world):
            return Decision(self._idle(world), shout.name, NO_SIGNAL, done=True)
        actions = list(self._idle(world))
        actions[self.robot] = self.teacher.act(world, shout)
        for agent in self.followers:
            agent.state(world)
            actions[agent.robot] = agent.act(world, shout)
        return Decision(tuple(actions), shout.name, NO_SIGNAL)

    def _idle(self, world: World) -> tuple[Action, ...]:
        return tuple(IDLE for _ in world.robots)
