// Segment every two-slice stack of a folder; save each one's label stack, tables and overlay picture.
// Arguments: the input and the output folder, separated by a space (paths without spaces).
// A stack that fails gets its line below and <name>-error.txt in the output folder; the others go on.
// Plain ImageJ's -batch mode finds the classes of a plugin jar only once its commands are loaded.
List.setCommands;
args = split(getArgument(), " ");
input = args[0]; output = args[1];
setBatchMode(true);
list = getFileList(input);
stacks = 0; failed = 0;
for (i = 0; i < list.length; i++) {
    if (!endsWith(list[i], ".tif")) continue;
    stacks++;
    // opens the stack, segments it, writes <name>-labels.tif, -parts.csv, -joints.csv, -overlay.png and -overlay.svg
    result = call("org.rigidparts.plugin.RigidPartsMacro.segmentFile", input + "/" + list[i],
        "method=feature save_to=[" + output + "]");
    if (startsWith(result, "error: ")) failed++;
    print("[" + stacks + "] " + list[i] + ": " + result);
}
print(stacks + " stacks, " + failed + " failed");
