format: pipetool/scene-1
name: room_0042
cell: 0.1
room: [8.5, 5.4, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.8]
- kind: column
  min: [0.0, 4.9, 0.0]
  max: [0.5, 5.4, 2.8]
- kind: column
  min: [8.0, 0.0, 0.0]
  max: [8.5, 0.5, 2.8]
- kind: column
  min: [8.0, 4.9, 0.0]
  max: [8.5, 5.4, 2.8]
- kind: column
  min: [4.1, 0.0, 0.0]
  max: [4.6, 0.5, 2.8]
- kind: column
  min: [4.1, 4.9, 0.0]
  max: [4.6, 5.4, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [8.5, 0.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 5.1, 2.0]
  max: [8.5, 5.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.3, 5.4, 2.8]
  role: main
- kind: beam
  min: [8.2, 0.0, 2.0]
  max: [8.5, 5.4, 2.8]
  role: main
- kind: beam
  min: [4.2, 0.0, 2.0]
  max: [4.5, 5.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 2.5, 2.4]
  max: [8.5, 2.7, 2.8]
  role: secondary
pipes:
- id: p1
  start: [8.5, 1.05, 1.15]
  end: [7.35, 5.4, 1.65]
  diameter: 0.1
