// The JavaScript API of Graspwright, as `graspwright --offscreen --script F.js` and the GUI's
// scripting see it. Units: metres, radians. Every edit is one undo step and goes through the same
// undo commands as the GUI. Functions throw an Error (with file, line and column where a file is
// involved) when they fail; an uncaught error ends a --script run with exit status 1.

/** The application: files, undo, pictures, exit. */
declare const app: {
    /** The Graspwright version, e.g. "0.1.0". */
    readonly version: string;
    /** The open document's file, "" when untitled. */
    readonly fileName: string;
    /** True when there are unsaved changes. */
    readonly modified: boolean;
    /** Commands on the undo stack (done and undone). */
    readonly undoCount: number;
    /** Commands done: undoCount minus those undone. */
    readonly undoIndex: number;

    /** Opens a world (.gwworld.xml) or a hand (URDF); the document stays as it was on failure. */
    open(path: string): void;
    /** Replaces the hand (URDF or .gwhand.xml), keeping the objects; one undo step. */
    loadHand(path: string): void;
    /** Adds an object (URDF, mesh or .gwobject.xml); one undo step. */
    loadObject(path: string): void;
    /** Saves the world atomically, to `path` or to the current file. */
    save(path?: string): void;
    undo(): void;
    redo(): void;
    /**
     * Writes a PNG of the whole main window, 3D view included, or of one panel ("Joints", "Wrist",
     * "Fingertips", "Grasp", "Object", "History"), brought to the front first.
     */
    screenshot(path: string, panel?: string): void;
    /** Ends the script; the process exits with `code` (default 0). */
    quit(code?: number): void;
};

/** The hand of the open world. */
declare const hand: {
    /** The hand's name from its URDF, "" when no hand is loaded. */
    readonly name: string;
    /** Actuated joints (mimic joints excluded), parents before children, one finger after another. */
    readonly joints: string[];
    /** A joint's value in radians (revolute) or metres (prismatic). Throws RangeError for an unknown name. */
    joint(name: string): number;
    /**
     * Sets a joint, clamped to its limits, as one undo step: the command the joint slider pushes.
     * Throws RangeError for an unknown joint or a value that is not a finite number.
     */
    setJoint(name: string, value: number): void;
    /** The fingers of the hand (from its description, or detected from the URDF). */
    readonly fingers: string[];
    /** The wrist (the hand's base) in "world" (default) or "object" (the first object's frame). */
    wristPose(frame?: "world" | "object"): Pose;
    /** Moves the wrist; keys left out keep their values. One undo step. */
    setWristPose(pose: Partial<Pose>, frame?: "world" | "object"): void;
    /** A finger's contact point in "world" (default) or "palm" coordinates, metres. */
    fingertip(finger: string, frame?: "world" | "palm"): [number, number, number];
    /**
     * Moves a fingertip there by IK, the other fingertips held; one undo step. Returns the residual in
     * metres: 0 when reached, how far it stays away when the target is out of reach.
     */
    setFingertip(finger: string, position: [number, number, number], frame?: "world" | "palm"): number;
    /** Applies a named preshape ("open", "closed", and those of the hand description); one undo step. */
    preshape(name: string): void;
};

/** x, y, z in metres; roll, pitch, yaw in radians (R = Rz(yaw) Ry(pitch) Rx(roll)). */
interface Pose {
    x: number;
    y: number;
    z: number;
    roll: number;
    pitch: number;
    yaw: number;
}

/** The grasp being made. */
declare const grasp: {
    /** "fingertip" (precision) or "whole-hand" (power); setting it is one undo step. */
    type: "fingertip" | "whole-hand";
    /**
     * Moves the wrist so the grasp meets the first object: "cylindrical" (paper eq. 1:
     * C_h = P1/4 + P2/4 + P3/2 on the object's centre, X on its long axis), "spherical" (eq. 2:
     * C_h = (P1 + P2 + P3)/3), or "points": least squares onto `targets`, one world point per finger.
     */
    align(kind: "cylindrical" | "spherical" | "points", targets?: [number, number, number][]): void;
    /** Appends the hand as it is to the finger path, one second after the last waypoint. */
    recordWaypoint(phase: string): void;
    removeWaypoint(index: number): void;
    waypoints(): { phase: string; time: number }[];
    /** Joint values by name that the finger path passes through at `time` seconds. */
    jointsAt(time: number): { [joint: string]: number };
    /** A finger's desired contact force in newtons, and whether it is active (force controlled). */
    setContact(finger: string, force: number, active?: boolean): void;
    contact(finger: string): { force: number; active: boolean };
};

/** log and info go to standard output, warn and error to standard error. */
declare const console: {
    log(...values: unknown[]): void;
    info(...values: unknown[]): void;
    warn(...values: unknown[]): void;
    error(...values: unknown[]): void;
};
