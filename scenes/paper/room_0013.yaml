format: pipetool/scene-1
name: room_0013
cell: 0.1
room: [7.9, 6.9, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.8]
- kind: column
  min: [0.0, 6.4, 0.0]
  max: [0.5, 6.9, 2.8]
- kind: column
  min: [7.4, 0.0, 0.0]
  max: [7.9, 0.5, 2.8]
- kind: column
  min: [7.4, 6.4, 0.0]
  max: [7.9, 6.9, 2.8]
- kind: column
  min: [3.5, 0.0, 0.0]
  max: [4.0, 0.5, 2.8]
- kind: column
  min: [3.5, 6.4, 0.0]
  max: [4.0, 6.9, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [7.9, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 6.5, 2.0]
  max: [7.9, 6.9, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.4, 6.9, 2.8]
  role: main
- kind: beam
  min: [7.5, 0.0, 2.0]
  max: [7.9, 6.9, 2.8]
  role: main
- kind: beam
  min: [3.5, 0.0, 2.0]
  max: [3.9, 6.9, 2.8]
  role: main
- kind: beam
  min: [0.0, 3.2, 2.2]
  max: [7.9, 3.4, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 5.8, 2.2]
  max: [7.9, 6.0, 2.8]
  role: secondary
pipes:
- id: p1
  start: [0.0, 2.15, 1.55]
  end: [2.35, 6.9, 0.85]
  diameter: 0.1
