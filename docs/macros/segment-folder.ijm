// Segment every two-slice stack of a folder; save each one's label stack, tables and overlay picture.
// Arguments: the input and the output folder, separated by a space (paths without spaces).
args = split(getArgument(), " ");
input = args[0]; output = args[1];
setBatchMode(true);
list = getFileList(input);
for (i = 0; i < list.length; i++) {
    if (!endsWith(list[i], ".tif")) continue;
    open(input + "/" + list[i]);
    // save_to writes <name>-labels.tif, -parts.csv, -joints.csv and -overlay.png, also when headless
    run("Segment Rigid Parts...", "method=feature save_to=[" + output + "]");
    close("*");
    print(list[i] + " done");
}
