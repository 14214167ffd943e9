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
    /** Saves the world atomically, to `path` or to the current file. */
    save(path?: string): void;
    undo(): void;
    redo(): void;
    /** Writes a PNG of the whole main window, 3D view included. */
    screenshot(path: string): void;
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
};

/** log and info go to standard output, warn and error to standard error. */
declare const console: {
    log(...values: unknown[]): void;
    info(...values: unknown[]): void;
    warn(...values: unknown[]): void;
    error(...values: unknown[]): void;
};
