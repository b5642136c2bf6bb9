format: pipetool/scene-1
name: room_0039
cell: 0.1
room: [7.8, 5.8, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.6]
- kind: column
  min: [0.0, 5.3, 0.0]
  max: [0.5, 5.8, 3.6]
- kind: column
  min: [7.3, 0.0, 0.0]
  max: [7.8, 0.5, 3.6]
- kind: column
  min: [7.3, 5.3, 0.0]
  max: [7.8, 5.8, 3.6]
- kind: column
  min: [3.7, 0.0, 0.0]
  max: [4.2, 0.5, 3.6]
- kind: column
  min: [3.7, 5.3, 0.0]
  max: [4.2, 5.8, 3.6]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [7.8, 0.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 5.5, 3.0]
  max: [7.8, 5.8, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 5.8, 3.6]
  role: main
- kind: beam
  min: [7.5, 0.0, 3.0]
  max: [7.8, 5.8, 3.6]
  role: main
- kind: beam
  min: [3.8, 0.0, 3.0]
  max: [4.1, 5.8, 3.6]
  role: main
- kind: beam
  min: [0.0, 2.1, 3.2]
  max: [7.8, 2.3, 3.6]
  role: secondary
pipes:
- id: p1
  start: [7.8, 3.15, 1.75]
  end: [5.25, 0.0, 2.05]
  diameter: 0.1
